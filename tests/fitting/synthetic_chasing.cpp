// Synthetic sessions: a uniform random schedule shown to ChasingSubject, the sampled hand, and
// perturbations that act on the chain of reach targets (onset, duration, goal), re-deriving starts
// and amplitudes.
#include "synthetic_chasing.hpp"

#include <algorithm>
#include <cmath>

#include "fitting/core/random.hpp"

namespace chaserig::fitting::synthetic {
namespace {

Submovement make_submovement(double onset_s, double duration_s, const Vec3& start,
                             const Vec3& goal) {
  Submovement s;
  s.onset_s = onset_s;
  s.duration_s = duration_s;
  s.start_m = start;
  s.displacement_m = goal - start;
  s.amplitude_m = norm(s.displacement_m);
  s.peak_speed_mps = 1.875 * s.amplitude_m / duration_s;
  return s;
}

}  // namespace

SyntheticSession simulate_session(const ModelParams& params, std::uint64_t seed,
                                  const SessionSpec& spec) {
  Rng rng(seed);
  const Vec3 centre{spec.screen_width_m / 2, spec.screen_height_m / 2, spec.hover_z_m};
  ChasingSubject subject(params, seed ^ 0x9e3779b97f4a7c15ULL, centre);
  SyntheticSession session;
  session.initial_hand = centre;
  subject.on_reach_planned([&](const PlannedReach& r) { session.reaches.push_back(r); });
  double t = 0.5;
  for (int i = 0; t < spec.duration_s;
       ++i, t += rng.uniform(spec.min_interval_s, spec.max_interval_s)) {
    const double px = rng.uniform(spec.margin_m, spec.screen_width_m - spec.margin_m),
                 py = rng.uniform(spec.margin_m, spec.screen_height_m - spec.margin_m);
    subject.show_target(i, t, {px, py, spec.hover_z_m});
    session.stimuli.push_back({i, t, {px, py, 0.0}});
  }
  subject.advance_to(spec.duration_s + 5.0);
  for (const auto& r : session.reaches) session.submovements.push_back(to_submovement(r));
  return session;
}

Submovement to_submovement(const PlannedReach& r) {
  return make_submovement(r.onset_s, r.duration_s, r.start, r.end());
}

RawTrajectory sample_trajectory(const SyntheticSession& session, double duration_s,
                                const Sampling& sampling) {
  const auto n = static_cast<std::size_t>(duration_s * sampling.rate_hz);
  std::vector<double> times(n);
  for (std::size_t i = 0; i < n; ++i) times[i] = static_cast<double>(i) / sampling.rate_hz;
  return sample_trajectory_at(session, times, sampling);
}

RawTrajectory sample_trajectory_at(const SyntheticSession& session,
                                   const std::vector<double>& times_s, const Sampling& sampling) {
  Rng rng(sampling.seed);
  const auto& reaches = session.reaches;  // in onset order
  RawTrajectory raw;
  raw.t_s.reserve(times_s.size());
  raw.position_m.reserve(times_s.size());
  // Reaches before `first` have all ended: their displacements are summed once into `settled`.
  Vec3 settled = session.initial_hand;
  std::size_t first = 0;
  for (const double t : times_s) {
    while (first < reaches.size() && reaches[first].end_s() <= t) {
      settled = settled + reaches[first++].displacement;
    }
    Vec3 p = settled;
    for (std::size_t k = first; k < reaches.size() && reaches[k].onset_s <= t; ++k) {
      p = p + reaches[k].offset_at(t);
    }
    for (double& c : p) c += rng.normal(0.0, sampling.noise_m);
    raw.t_s.push_back(t);
    raw.position_m.push_back(p);
  }
  return raw;
}

PerturbedSubmovements perturb(const std::vector<Submovement>& truth, std::uint64_t seed,
                              const Perturbation& p) {
  struct Item {
    double onset_s, duration_s;
    Vec3 goal;
    int source;
  };
  if (truth.empty()) return {};
  Rng rng(seed);
  const auto unit = [&] { return rng.uniform(0.0, 1.0); };
  const auto normal = [&] { return rng.normal(0.0, 1.0); };

  std::vector<Item> items;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Submovement& t = truth[i];
    const bool missed = t.amplitude_m < p.drop_below_m && rng.chance(p.drop_probability);
    if (missed) continue;
    if (t.amplitude_m >= p.split_above_m && rng.chance(p.split_probability)) {
      // Two overlapping pulses through a via point off the straight path (feature 4's shape).
      const Vec3 d = t.displacement_m;
      const Vec3 side{-d[1], d[0], 0.0};
      const Vec3 via = t.start_m + 0.55 * d + (0.15 * unit()) * side;
      items.push_back({t.onset_s, 0.6 * t.duration_s, via, static_cast<int>(i)});
      items.push_back(
          {t.onset_s + 0.35 * t.duration_s, 0.65 * t.duration_s, t.end_m(), static_cast<int>(i)});
      continue;
    }
    items.push_back({t.onset_s, t.duration_s, t.end_m(), static_cast<int>(i)});
  }
  const double t0 = truth.front().onset_s, t1 = truth.back().end_s();
  const int n_spurious = static_cast<int>(std::lround(p.spurious_per_s * (t1 - t0)));
  for (int k = 0; k < n_spurious; ++k) {
    const double onset = t0 + unit() * (t1 - t0);
    // Its goal is the chain's goal just before it plus a small random step.
    Vec3 before = truth.front().start_m;
    for (const Item& it : items) {
      if (it.onset_s <= onset) before = it.goal;
    }
    Vec3 dir{normal(), normal(), 0.3 * normal()};
    const double amp = 0.002 + 0.008 * unit();
    const Vec3 goal = before + (amp / norm(dir)) * dir;
    items.push_back({onset, 0.1 + 0.15 * unit(), goal, -1});
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.onset_s < b.onset_s; });
  }
  for (Item& it : items) {
    it.onset_s += p.onset_sd_s * normal();
    it.duration_s = std::max(0.03, it.duration_s + p.duration_sd_s * normal());
    for (double& g : it.goal) g += p.endpoint_sd_m * normal();
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.onset_s < b.onset_s; });
  PerturbedSubmovements out;
  Vec3 start = truth.front().start_m;
  for (const Item& it : items) {
    out.submovements.push_back(make_submovement(it.onset_s, it.duration_s, start, it.goal));
    out.source.push_back(it.source);
    start = it.goal;
  }
  return out;
}

}  // namespace chaserig::fitting::synthetic
