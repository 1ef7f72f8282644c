// The windowed greedy fit of one segment (segment_fit.hpp): windows of window_s committed every
// commit_s, pulses added while they beat the noise test, refitted where they overlap.
#include "fitting/segment_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fitting/min_jerk.hpp"
#include "fitting/pulse_fit.hpp"
#include "fitting/segment_decomposer.hpp"

namespace chaserig::fitting {
namespace {

// A residual bump wider than this is usually two reaches merged; a shorter seed can still grow.
constexpr double kMaxSeedDuration_s = 0.6;
// The moves after the greedy steps run at most this many times over (see finish): a third pass
// changed no count of seeds short of the floors on seeds 1-60 and cost 12 % more CPU.
constexpr int kMovePasses = 2;
// A window is explained to the noise when its squared error is within this of the noise's.
constexpr double kNoiseLevel = 2.0;
// A window's fit is far from the noise when its squared error is more than this times the noise's:
// fits of fast reaches sit at up to ~6 times it with the true pulses (the 10 Hz low-pass bends
// bells of 0.2 s; quick subject at 240 Hz), a search stopped short at 17-40 times it. Such a fit
// is also continued without the cancellation term (see fit_window).
constexpr double kFarFromNoise = 10.0;
// A penalised fit the cancellation term steered is refitted without the term when its squared
// error is more than this times the noise's (see fit_window). The refit's acceptance tests hold
// what its lower trigger lets in, and its search alone regrows long patched pulses (split_long):
// seeds short of the floors over seeds 1-100 82 at 10, 77 at 5 and 4, 75 at 3, 73 at 2, the
// explained-to-the-noise level (CPU of the benchmark's conditions within 1.5 % of 3; before the
// split_long move and the round's other changes, 2 had doubled the CPU of quick subjects).
constexpr double kSteeredFarFromNoise = 2.0;
// A fit without the cancellation term that leaves at most this share of the penalised fit's error
// above the noise is the better fit even short of the noise (see fit_window).
constexpr double kMisfitLeft = 0.1;
// A pulse cut off by the recording's start or end is reported when at least this fraction of its
// duration was recorded: a quarter shows the bell's curvature, which fixes its width and so its
// size (synthetic sessions cut mid-reach: onset, duration and amplitude within a few per cent).
constexpr double kMinSeenFraction = 0.25;

double bell(double t_s, double onset_s, double duration_s) {
  return min_jerk_velocity_shape((t_s - onset_s) / duration_s) / duration_s;
}

}  // namespace

SegmentFit SegmentDecomposer::run() {
  const std::size_t n = seg_.size();
  const double dt = seg_.dt_s;
  const auto window = static_cast<std::size_t>(std::lround(o_.window_s / dt)) + 1;
  const auto stride =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o_.commit_s / dt)));
  std::vector<Pulse> carry;
  bool first = true;
  for (std::size_t i0 = 0; i0 < n; i0 += stride) {
    const bool last = seg_.end_s() - seg_.time_at(i0) <= o_.window_s + 0.5 * o_.commit_s;
    const std::size_t i1 = last ? n : std::min(n, i0 + window);
    fit_window(i0, i1, first, last, carry);
    first = false;
    if (last) break;
  }
  // A window may keep a pulse starting a little before the previous window's last one.
  std::stable_sort(out_.pulses.begin(), out_.pulses.end(),
                   [](const FitPulse& a, const FitPulse& b) { return a.onset_s < b.onset_s; });
  out_.error = total_error(out_.pulses, out_.truncated);
  out_.oversized_dropped = oversized_dropped_;
  out_.oversized_kept = oversized_kept_;
  return out_;
}

PulseFitConfig SegmentDecomposer::config(PulseBasis basis, int channels, bool constant) const {
  PulseFitConfig c;
  c.basis = basis;
  c.channels = channels;
  c.constant_term = constant;
  c.min_duration_s = o_.min_duration_s;
  c.max_duration_s = o_.max_duration_s;
  c.min_spacing_s = o_.min_onset_spacing_s;
  c.max_iterations = o_.max_iterations;
  if (basis == PulseBasis::Velocity) c.converged_gain = o_.converged_gain_fraction * min_gain_;
  return c;
}

std::vector<double> SegmentDecomposer::velocity_data(std::size_t i0, std::size_t i1) const {
  std::vector<double> y;
  y.reserve((i1 - i0) / stride_ * static_cast<std::size_t>(channels_) + 3);
  for (std::size_t i = i0; i < i1; i += stride_) {
    const double t = seg_.time_at(i);
    if (vector_) {
      Vec3 v = seg_.velocity_mps[i];
      for_recent(t, [&](const FitPulse& p) {
        v = v - bell(t, p.onset_s, p.duration_s) * p.displacement_m;
      });
      y.insert(y.end(), v.begin(), v.end());
    } else {
      double s = seg_.speed_mps[i];
      for_recent(
          t, [&](const FitPulse& p) { s -= p.speed_area_m * bell(t, p.onset_s, p.duration_s); });
      y.push_back(s);
    }
  }
  return y;
}

std::vector<double> SegmentDecomposer::position_data(std::size_t i0, std::size_t i1) const {
  std::vector<double> y;
  y.reserve((i1 - i0) * 3);
  const double t0 = seg_.time_at(i0);
  Vec3 settled{};  // committed pulses over before the window: a constant the offset absorbs
  std::vector<const FitPulse*> running;
  for (const FitPulse& p : out_.pulses) {
    if (p.onset_s + p.duration_s < t0) {
      settled = settled + p.displacement_m;
    } else {
      running.push_back(&p);
    }
  }
  for (std::size_t i = i0; i < i1; ++i) {
    const double t = seg_.time_at(i);
    Vec3 x = seg_.position_m[i] - settled;
    for (const FitPulse* p : running) {
      x = x - min_jerk_position_shape((t - p->onset_s) / p->duration_s) * p->displacement_m;
    }
    y.insert(y.end(), x.begin(), x.end());
  }
  return y;
}

PulseFit& SegmentDecomposer::position_fit() {
  if (!position_fit_) {
    position_fit_.emplace(seg_.time_at(window_i0_), seg_.dt_s,
                          position_data(window_i0_, window_i1_),
                          config(PulseBasis::Position, 3, true));
  }
  return *position_fit_;
}

// The error of the window's positions for `pulses` refined there over [from_s, to_s]. The
// velocities are low-passed differences, whose noise grows with frequency: two fits a little
// apart in their velocity error may lie far apart in the likelihood of the positions, which a
// reach's slow shape (its duration) mostly changes (paper seed 15 at 120 Hz).
double SegmentDecomposer::position_error(std::vector<Pulse> pulses, double from_s, double to_s) {
  return position_fit().refine(pulses, from_s, to_s);
}

// A new pulse centred on the largest residual, as wide as the residual's half-maximum span.
bool SegmentDecomposer::seed(const PulseFit& fit, const std::vector<bool>& excluded,
                             Pulse& p) const {
  const std::vector<double> r = fit.residual();
  const std::size_t n = fit.size();
  const auto c = static_cast<std::size_t>(channels_);
  std::size_t best = n;
  double best_v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (excluded[i]) continue;
    double v = 0.0;
    if (vector_) {
      for (std::size_t k = 0; k < c; ++k) v += r[i * c + k] * r[i * c + k];
    } else {
      v = r[i] > 0.0 ? r[i] * r[i] : 0.0;  // a speed bell can only add speed
    }
    if (v > best_v) {
      best_v = v;
      best = i;
    }
  }
  if (best == n) return false;
  const double peak = std::sqrt(best_v);
  const auto along = [&](std::size_t i) {
    double v = 0.0;
    for (std::size_t k = 0; k < c; ++k) v += r[i * c + k] * r[best * c + k];
    return v / peak;
  };
  std::size_t lo = best, hi = best;
  while (lo > 0 && along(lo - 1) > 0.5 * peak) --lo;
  while (hi + 1 < n && along(hi + 1) > 0.5 * peak) ++hi;
  // A minimum-jerk bell is above half its peak for 0.541 of its duration.
  const double fwhm = static_cast<double>(hi - lo + 1) * fit.dt_s();
  p.duration_s =
      std::clamp(fwhm / 0.541, o_.min_duration_s, std::min(o_.max_duration_s, kMaxSeedDuration_s));
  p.onset_s = std::clamp(fit.time_at(best) - 0.5 * p.duration_s, p.onset_min_s, p.onset_max_s);
  return true;
}

// The window's velocity fit refined from `pulses` (PulseFit::refine), or its result again where
// the same timings were refined over the same span before: the refit without the cancellation
// term repeats the search with it up to the first step the term decided, and with it every
// refine. One solve of the result restores the fit's state (its residual, coefficients and
// cancellation are those of its last solve).
double SegmentDecomposer::refine(PulseFit& fit, std::vector<Pulse>& pulses, double free_from_s,
                                 double free_to_s) {
  const auto same_timings = [&](const std::vector<Pulse>& a) {
    return std::equal(a.begin(), a.end(), pulses.begin(), pulses.end(),
                      [](const Pulse& p, const Pulse& q) {
                        return p.onset_s == q.onset_s && p.duration_s == q.duration_s &&
                               p.onset_min_s == q.onset_min_s && p.onset_max_s == q.onset_max_s;
                      });
  };
  for (const Refined& r : refined_) {
    if (r.free_from_s == free_from_s && r.free_to_s == free_to_s && same_timings(r.start)) {
      pulses = r.result;
      return fit.solve(pulses);
    }
  }
  Refined r{free_from_s, free_to_s, pulses, {}};
  const double sse = fit.refine(pulses, free_from_s, free_to_s);
  r.result = pulses;
  refined_.push_back(std::move(r));
  return sse;
}

// The cost a move's candidate is judged by, for the fit's last solve, of `cand`. A candidate of
// the search with the cancellation term is also kept when it is the best so far without the
// term: a true reversal the term refuses may be found by a move there, never by the refit
// without it (see fit_window).
SegmentDecomposer::Cost SegmentDecomposer::penalised_cost(const PulseFit& fit,
                                                          const std::vector<Pulse>& cand,
                                                          double sse) {
  const Cost cost = cost_of(fit, sse, cand.size());
  if (vector_ && cancellation_weight_ > 0.0 && cost.without_term < unpenalised_best_cost_) {
    unpenalised_best_cost_ = cost.without_term;
    unpenalised_best_ = cand;
  }
  return cost;
}

// The greedy search: pulses added one at a time where the residual is largest while each pays
// its noise penalty. `bounded`: a candidate needing a pulse larger than the movement around it
// loses that pulse (so it does not grow, and counts as a miss). Returns the number added.
int SegmentDecomposer::grow(PulseFit& fit, std::vector<Pulse>& pulses, double& sse, std::size_t n,
                            double onset_min, double onset_max, bool bounded) {
  const double t0 = fit.time_at(0);
  double obj = objective(fit, sse);
  // E_normalized of this window: sum of squares * dt / (length * peak^2).
  const double scale = static_cast<double>(n) * peak2_;
  std::vector<bool> excluded(n, false);
  int rejected = 0, added = 0;
  while (added < o_.max_pulses_per_window) {
    const double e_normalized = sse / scale;
    if (e_normalized <= o_.window_threshold) break;
    // Two misses end the search; while the error is still gross (an RMS error above ~3% of the
    // peak speed, as on movements cut off by the end of a recording), two more seeds are tried.
    if (rejected >= (e_normalized > 1e-3 ? 4 : 2)) break;
    Pulse s;
    s.onset_min_s = onset_min;
    s.onset_max_s = onset_max;
    if (!seed(fit, excluded, s)) break;
    std::vector<Pulse> cand = pulses;
    cand.push_back(s);
    const double from = s.onset_s - o_.local_refine_s;
    const double to = s.onset_s + s.duration_s + o_.local_refine_s;
    double cand_sse = refine(fit, cand, from, to);
    if (!vector_) cand_sse = drop_negative(fit, cand, cand_sse, from, to);
    if (bounded) cand_sse = drop_oversized(fit, cand, cand_sse, from, to, false);
    const double cand_obj = objective(fit, cand_sse);
    if (cand.size() <= pulses.size() ||
        decide(obj - cand_obj < min_gain_, sse - cand_sse < min_gain_)) {
      // Not worth a pulse here: look elsewhere once more, then stop.
      const auto a =
          static_cast<std::size_t>(std::max(0.0, std::floor((s.onset_s - t0) / fit.dt_s())));
      const auto b = static_cast<std::size_t>(
          std::max(0.0, std::ceil((s.onset_s + s.duration_s - t0) / fit.dt_s())));
      for (std::size_t i = a; i < std::min(b, excluded.size()); ++i) excluded[i] = true;
      ++rejected;
      fit.solve(pulses);
      continue;
    }
    pulses = std::move(cand);
    sse = cand_sse;
    obj = cand_obj;
    rejected = 0;
    ++added;
  }
  return added;
}

// After the greedy steps: speed bells that turned negative go, nested patches are simplified,
// and the moves re-try overlapping pulses. A pass that removed a pulse (simplify, unpin, merge)
// leaves new neighbours for the moves to try (a patch removed from a staggered pair), so the
// moves run again, up to kMovePasses times, until a pass removes none.
double SegmentDecomposer::finish(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  if (!vector_) return drop_negative(fit, pulses, sse, -1e300, 1e300);
  for (int pass = 0; pass < kMovePasses; ++pass) {
    const std::size_t before = pulses.size();
    sse = simplify(fit, pulses, sse);
    if (!o_.refit_overlaps) return sse;
    sse = stretch_overlapping(fit, pulses, unpin(fit, pulses, sse));
    sse = shrink_overlapping(fit, pulses, sse);
    sse = nest_overlapping(fit, pulses, merge_overlapping(fit, pulses, sse));
    sse = merge_reversal_pieces(fit, pulses, split_long(fit, pulses, sse));
    if (pulses.size() == before) break;
  }
  return sse;
}

// The window's velocity fit from the carried pulses: greedy growth, simplification, and a
// regrowth refusing cancelling pairs where the first fit needed one. Returns the error.
double SegmentDecomposer::fit_velocity(PulseFit& fit, std::vector<Pulse>& pulses, std::size_t n,
                                       double onset_min, double onset_max) {
  double sse = refine(fit, pulses);
  const int added = grow(fit, pulses, sse, n, onset_min, onset_max, false);
  if (added == 0) return sse;
  // The greedy steps moved neighbourhoods; now everything together.
  sse = finish(fit, pulses, refine(fit, pulses));
  // A fit that needed a cancelling pair grows again from what is left, refusing such pairs.
  if (!vector_ || oversized(pulses) == pulses.size()) return sse;
  std::vector<Pulse> bounded = pulses;
  const int dropped = oversized_dropped_;
  double bounded_sse = drop_oversized(fit, bounded, sse);
  if (grow(fit, bounded, bounded_sse, n, onset_min, onset_max, true) > 0) {
    bounded_sse = drop_oversized(fit, bounded, finish(fit, bounded, refine(fit, bounded)));
  }
  // The bounded fit stands if it explains the window nearly as well (within three times the
  // error) and to the session's threshold; else the data need the pair (counted).
  if (bounded_sse <= 3.0 * sse && bounded_sse / (static_cast<double>(n) * peak2_) <= o_.threshold) {
    pulses = std::move(bounded);
    return bounded_sse;
  }
  oversized_dropped_ = dropped;
  ++oversized_kept_;
  return fit.solve(pulses);
}

void SegmentDecomposer::fit_window(std::size_t i0, std::size_t i1, bool first, bool last,
                                   std::vector<Pulse>& carry) {
  const double t0 = seg_.time_at(i0), t1 = seg_.time_at(i1 - 1);
  window_from_s_ = t0;
  window_to_s_ = t1;
  window_i0_ = i0;
  window_i1_ = i1;
  position_fit_.reset();
  commit_before_s_ = last ? std::numeric_limits<double>::infinity() : t0 + o_.commit_s;
  // A window may start a pulse a little before its first sample (a reach the previous window
  // left uncommitted), but no closer to a committed one than min_onset_spacing: else it fits
  // again, in pieces, what that pulse explains (onsets 30 ms apart at window boundaries).
  double onset_min = first ? t0 - 0.5 * o_.max_duration_s : t0 - 0.1;
  if (!out_.pulses.empty()) {
    double committed = -std::numeric_limits<double>::infinity();
    for_recent(t0, [&](const FitPulse& p) { committed = std::max(committed, p.onset_s); });
    onset_min = std::max(onset_min, committed + o_.min_onset_spacing_s);
    for (const Pulse& p : carry) onset_min = std::min(onset_min, p.onset_s);
  }
  const double onset_max = t1 - 0.05;
  PulseFit fit(t0, seg_.dt_s * static_cast<double>(stride_), velocity_data(i0, i1),
               config(PulseBasis::Velocity, channels_, false));
  std::vector<Pulse> pulses = carry;
  for (Pulse& p : pulses) {
    p.onset_min_s = onset_min;
    p.onset_max_s = onset_max;
  }
  const std::vector<Pulse> start = pulses;
  refined_.clear();
  unpenalised_best_.clear();
  unpenalised_best_cost_ = std::numeric_limits<double>::infinity();
  term_decided_ = false;
  const int dropped_before = oversized_dropped_, kept_before = oversized_kept_;
  const double sse = fit_velocity(fit, pulses, fit.size(), onset_min, onset_max);
  const double noise_sse = static_cast<double>(fit.size() * channels_) * noise_var_;
  // The cancellation term keeps spurious cancelling pairs out, but where a target jumps back
  // mid-reach the true pulses are such a pair, and the penalised search patches them with a
  // run of small, strongly overlapping pulses instead, or stops far from the data where a
  // decision of the term steered it (paper seed 20: reaches of 0.42, 0.30 and 0.54 m reversing
  // one another at 45.35-45.74 s, fitted by the previous window at the noise without the term
  // and carried, refitted here as two pulses that overlap little at 40 times the noise), or a
  // little way from it, at more than kSteeredFarFromNoise times its error (paper seed 36: reaches
  // of 0.43 and 0.47 s in one direction 0.18 s apart at 23.37 s fitted as one of 0.69 s; at
  // 120 Hz, seed 28: reaches of 0.34 m out and 0.17 m back at 45.15 s patched by a 1.33 s
  // pulse at between 2 and 3 times the noise). There
  // the window is fitted again without the term, and that fit stands if it has the lower
  // noise-penalised error (the greedy's own acceptance test without the term, and a margin
  // below), explains the window to the noise (where the movement is not minimum-jerk, as in real
  // drawing, pairs would cancel to fit its shape) or removes all but kMisfitLeft of the penalised
  // fit's error above it (where the penalised search stopped far from the data: quick subject at
  // 360 Hz, seed 34, a run of reversals at 26.5-27.3 s left at 220 times the noise, the fit without
  // the term at 3.8), has no pulse larger than the movement around it and none cut by the
  // recording's start or end. A pulse larger than the movement around it (but not than
  // kReversedReach times the segment's) is allowed when that fit explains the window to the noise:
  // with its lower noise-penalised error the data then need the pair (sluggish seed 20: reaches of
  // 0.47 m and 0.62 m out and back at 37.4 s, left by the penalised fit at twice the noise,
  // refitted at 1.08 times it, refused by the bound; seed 22: a 0.815 m reach between two reversals
  // at 47.3-48.0 s, larger than the 0.78 m the hand spans in that minute, patched at 7 times the
  // noise). The penalised fit may be near the noise too: a patchwork of more pulses that cancels
  // less (slow seed 33: reaches of 0.92 and 0.80 m out and back at 29.39 s fitted as four pulses
  // at 1.46 times the noise, where the pair is at 1.05 with one pulse fewer, six pulses' noise gain
  // lower).
  if (vector_ && o_.refit_overlaps && o_.cancellation_weight > 0.0 &&
      (has_overlapping_run(pulses) || (term_decided_ && sse > kSteeredFarFromNoise * noise_sse))) {
    const int dropped = oversized_dropped_, kept = oversized_kept_;
    // Only a search the term steered can end elsewhere without it (the 10-minute session of
    // the speed benchmark: 57 of the 91 windows refitted; the others repeated the fit).
    std::vector<Pulse> plain = pulses;
    double plain_sse = sse;
    if (term_decided_) {
      plain = start;
      cancellation_weight_ = 0.0;
      plain_sse = fit_velocity(fit, plain, fit.size(), onset_min, onset_max);
      cancellation_weight_ = o_.cancellation_weight;
    } else {
      // The term decided nothing: the fit without it is this one, with the same oversized
      // pulses dropped or kept (counted again, as its own run would count them).
      oversized_dropped_ += dropped - dropped_before;
      oversized_kept_ += kept - kept_before;
    }
    const auto penalised = [&](double e, std::size_t count) {
      return e + min_gain_ * static_cast<double>(count);
    };
    // A search the term steered can also stop short of the data where it refused a seed early,
    // while a patchwork elsewhere made any new pulse raise the cancellation, and never tried
    // that span again (sluggish seed 22: a 4 cm correction at 15.34 s refused while three pulses
    // cancelled at 13.5 s, the window left at 17 times the noise; the refit from the carried
    // pulses settled at 13.5 s in a cancelling pair of its own). Such a fit, far from the noise,
    // is also continued without the term, and the lower of the two fits without it by the
    // noise-penalised error is the refit.
    if (term_decided_ && sse > kFarFromNoise * noise_sse) {
      const int plain_dropped = oversized_dropped_, plain_kept = oversized_kept_;
      std::vector<Pulse> continued = pulses;
      cancellation_weight_ = 0.0;
      const double continued_sse = fit_velocity(fit, continued, fit.size(), onset_min, onset_max);
      cancellation_weight_ = o_.cancellation_weight;
      if (penalised(continued_sse, continued.size()) < penalised(plain_sse, plain.size())) {
        plain = std::move(continued);
        plain_sse = continued_sse;
      } else {
        oversized_dropped_ = plain_dropped;
        oversized_kept_ = plain_kept;
      }
    }
    // A move of the search with the term may have found what the refit without it misses: a
    // reversal whose pair the term refused (paper seed 13: reaches of 0.32 m out and back 0.18 s
    // apart at 20.3 s, found by stretching the first, refitted as a patchwork of four without
    // the term). The best such candidate stands in for that refit where it has the lower cost
    // and no more pulses than either fit: with more, it may be a patchwork the term kept out.
    if (!unpenalised_best_.empty() &&
        unpenalised_best_.size() <= std::min(pulses.size(), plain.size()) &&
        unpenalised_best_cost_ < penalised(plain_sse, plain.size())) {
      plain = unpenalised_best_;
      plain_sse = fit.solve(plain);
    }
    // Of a pulse cut by the recording only part is seen, and a cancelling partner could
    // inflate it unchecked (oversized() cannot judge it): no such pulse may overlap one opposed
    // to it by more than half the shorter. One apart from the pair stands (paper seed 95: reaches
    // of 0.50 m out and 0.39 m back at 57.6 s, refitted at the noise, refused for a small reach
    // running past the end at 60 s).
    const auto partial = [&](const Pulse& p) {
      return (first && p.onset_s < t0) || (last && p.onset_s + p.duration_s > t1);
    };
    const auto cancelled_partial = [&](const Pulse& p) {
      return partial(p) && std::any_of(plain.begin(), plain.end(), [&](const Pulse& q) {
               return &q != &p && overlap_s(p, q) > 0.5 * std::min(p.duration_s, q.duration_s) &&
                      coef_dot(p, q) < 0.0;
             });
    };
    // With no fewer pulses, the fit without the term must win by one pulse's noise gain: errors
    // closer than fitting noise gives are the same fit to the data, and then the one that
    // cancels less stands (flat seed 18: a 1.5 cm correction of 0.55 s before a 29 cm reach
    // fitted as 0.82 s and 2.7 cm, 4e-5 lower in error where min_gain is 5e-3).
    const double margin = plain.size() < pulses.size() ? 0.0 : min_gain_;
    if (penalised(plain_sse, plain.size()) + margin < penalised(sse, pulses.size()) &&
        (plain_sse <= kNoiseLevel * noise_sse ||
         plain_sse - noise_sse <= kMisfitLeft * (sse - noise_sse)) &&
        (oversized(plain) == plain.size() ||
         (plain_sse <= kNoiseLevel * noise_sse &&
          std::none_of(plain.begin(), plain.end(),
                       [&](const Pulse& p) { return larger_than_segment(p, true); }))) &&
        std::none_of(plain.begin(), plain.end(), cancelled_partial)) {
      pulses = std::move(plain);
    } else {
      oversized_dropped_ = dropped;
      oversized_kept_ = kept;
      fit.solve(pulses);  // the coefficients below are read from the fit's last solve
    }
  }

  std::vector<double> area(pulses.size());
  for (std::size_t k = 0; k < pulses.size(); ++k) area[k] = pulses[k].coef[0];
  if (!pulses.empty()) {
    PulseFit& pos = position_fit();
    if (vector_ && o_.refine_positions) {
      // The positions' drift and offsets can pull the timings into a cancelling pair again;
      // then the velocity fit's timings stand and only the displacements come from positions.
      const std::vector<Pulse> velocity_fit = pulses;
      pos.refine(pulses);
      if (oversized(pulses) < pulses.size()) {
        pulses = velocity_fit;
        pos.solve(pulses);
        if (oversized(pulses) < pulses.size()) pulses = velocity_fit;
      }
    } else if (!vector_) {
      pos.solve(pulses);  // eq. 8-9: displacements for the speed fit's timings
    }
  }
  const double commit_before = commit_before_s_;
  carry.clear();
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    const Pulse& p = pulses[k];
    if (p.onset_s >= commit_before) {
      carry.push_back(p);
      continue;
    }
    FitPulse f;
    f.onset_s = p.onset_s;
    f.duration_s = p.duration_s;
    f.displacement_m = {p.coef[0], p.coef[1], p.coef[2]};
    f.speed_area_m = vector_ ? norm(f.displacement_m) : area[k];
    // A pulse cut off by the start or end of the recording is a partial pulse (onset before
    // the first sample or end after the last), reported like any other. Only when less than
    // kMinSeenFraction of its duration was recorded is its size unknown (such a sliver of a
    // flank may fit as metres): then it explains the samples but is not reported.
    const double seen = std::min(p.onset_s + p.duration_s, last ? t1 : 1e300) -
                        std::max(p.onset_s, first ? t0 : -1e300);
    const bool sliver = seen < kMinSeenFraction * p.duration_s;
    (sliver ? out_.truncated : out_.pulses).push_back(f);
  }
}

// Speed bells have positive areas; one that turned negative is removed and the rest refitted.
double SegmentDecomposer::drop_negative(PulseFit& fit, std::vector<Pulse>& pulses, double sse,
                                        double free_from_s, double free_to_s) {
  for (int round = 0; round < 4; ++round) {
    const auto bad = std::remove_if(pulses.begin(), pulses.end(),
                                    [](const Pulse& p) { return p.coef[0] <= 0.0; });
    if (bad == pulses.end()) break;
    pulses.erase(bad, pulses.end());
    sse = refine(fit, pulses, free_from_s, free_to_s);
  }
  return sse;
}

double SegmentDecomposer::total_error(std::vector<FitPulse> pulses,
                                      const std::vector<FitPulse>& extra) const {
  pulses.insert(pulses.end(), extra.begin(), extra.end());
  std::sort(pulses.begin(), pulses.end(),
            [](const FitPulse& a, const FitPulse& b) { return a.onset_s < b.onset_s; });
  double sum = 0.0;
  std::size_t k0 = 0;
  for (std::size_t i = 0; i < seg_.size(); ++i) {
    const double t = seg_.time_at(i);
    while (k0 < pulses.size() && pulses[k0].onset_s + o_.max_duration_s < t) {
      ++k0;
    }
    Vec3 v{};
    double s = 0.0;
    for (std::size_t k = k0; k < pulses.size() && pulses[k].onset_s < t; ++k) {
      const FitPulse& p = pulses[k];
      const double b = bell(t, p.onset_s, p.duration_s);
      v = v + b * p.displacement_m;
      s += b * p.speed_area_m;
    }
    const double e =
        vector_ ? std::pow(norm(seg_.velocity_mps[i] - v), 2) : std::pow(seg_.speed_mps[i] - s, 2);
    sum += e;
  }
  return sum * seg_.dt_s;
}

SegmentFit fit_segment(const Segment& seg, const DecomposeOptions& o, std::size_t velocity_stride,
                       double peak_speed, double min_gain, double sigma, double noise_var) {
  return SegmentDecomposer(seg, o, velocity_stride, peak_speed, min_gain, sigma, noise_var).run();
}

}  // namespace chaserig::fitting
