// Scores a decomposition against ground-truth reaches: one-to-one onset matching, detection F1,
// R^2 of durations and amplitudes over matched pairs, and R^2 of the reconstructed speed.
#pragma once

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "fitting/chasing_subject.hpp"
#include "fitting/decompose.hpp"

namespace chaserig::fitting::testing {

struct ScoreOptions {
  double match_window_s = 0.04;   // a match is an onset within this
  double min_amplitude_m = 0.01;  // only submovements at least this long count
  double begin_s = 0.0;           // onsets in [begin, end) are scored
  double end_s = 1e300;
};

// Pairs and samples pooled over sessions, so several seeds give one score.
struct ScoreTally {
  int true_pos = 0, false_pos = 0, false_neg = 0;
  std::vector<std::pair<double, double>> duration, amplitude, speed;  // (truth, fit)

  double f1() const {
    const double d = 2.0 * true_pos + false_pos + false_neg;
    return d > 0 ? 2.0 * true_pos / d : 1.0;
  }
  static double r2(const std::vector<std::pair<double, double>>& v) {
    if (v.empty()) return 0.0;
    double mean = 0.0;
    for (const auto& p : v) mean += p.first;
    mean /= static_cast<double>(v.size());
    double res = 0.0, tot = 0.0;
    for (const auto& [truth, fit] : v) {
      res += (truth - fit) * (truth - fit);
      tot += (truth - mean) * (truth - mean);
    }
    return tot > 0.0 ? 1.0 - res / tot : 0.0;
  }
};

// Pairs with onsets within the window are matched one-to-one, greedily, best first by onset
// distance plus relative amplitude difference (so a 30 cm reach is not paired with a 5 mm
// correction 10 ms away while its own fit is 20 ms away). Small submovements take part in the
// matching but count neither way, so a fit that splits off a 5 mm correction is not penalised.
inline void score(const std::vector<PlannedReach>& truth, const std::vector<Submovement>& found,
                  const std::vector<double>& sample_times_s, const ScoreOptions& o,
                  ScoreTally& tally) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    for (std::size_t j = 0; j < found.size(); ++j) {
      const double d = std::abs(truth[i].onset_s - found[j].onset_s);
      if (d > o.match_window_s) continue;
      const double a = norm(truth[i].displacement), b = found[j].amplitude_m;
      const double mismatch = std::abs(a - b) / std::max({a, b, 1e-9});
      pairs.emplace_back(d / o.match_window_s + mismatch, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> match_of_truth(truth.size(), -1), match_of_found(found.size(), -1);
  for (const auto& [d, i, j] : pairs) {
    if (match_of_truth[i] >= 0 || match_of_found[j] >= 0) continue;
    match_of_truth[i] = static_cast<int>(j);
    match_of_found[j] = static_cast<int>(i);
  }
  const auto in_range = [&](double t) { return t >= o.begin_s && t < o.end_s; };
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double amp = norm(truth[i].displacement);
    if (amp < o.min_amplitude_m || !in_range(truth[i].onset_s)) continue;
    if (match_of_truth[i] < 0) {
      ++tally.false_neg;
      continue;
    }
    const Submovement& m = found[static_cast<std::size_t>(match_of_truth[i])];
    ++tally.true_pos;
    tally.duration.emplace_back(truth[i].duration_s, m.duration_s);
    tally.amplitude.emplace_back(amp, m.amplitude_m);
  }
  for (std::size_t j = 0; j < found.size(); ++j) {
    if (match_of_found[j] < 0 && found[j].amplitude_m >= o.min_amplitude_m &&
        in_range(found[j].onset_s)) {
      ++tally.false_pos;
    }
  }
  for (double t : sample_times_s) {
    if (!in_range(t)) continue;
    Vec3 v{};
    for (const auto& r : truth) v = v + r.velocity_at(t);
    tally.speed.emplace_back(norm(v), norm(submovement_velocity(found, t)));
  }
}

// How often the truth lies within one standard error of the fit: over the scored true reaches
// whose nearest fitted onset is within the match window (and that has standard errors), the
// shares of onsets, durations and amplitudes within that fit's errors. About 0.68 is right.
struct SeCoverage {
  int pairs = 0, onset = 0, duration = 0, amplitude = 0;

  void add(const std::vector<PlannedReach>& truth, const std::vector<Submovement>& found,
           const ScoreOptions& o) {
    for (const PlannedReach& r : truth) {
      const double amp = norm(r.displacement);
      if (amp < o.min_amplitude_m || r.onset_s < o.begin_s || r.onset_s >= o.end_s) continue;
      const auto near =
          std::min_element(found.begin(), found.end(), [&](const auto& a, const auto& b) {
            return std::abs(a.onset_s - r.onset_s) < std::abs(b.onset_s - r.onset_s);
          });
      if (near == found.end() || !near->se ||
          std::abs(near->onset_s - r.onset_s) > o.match_window_s) {
        continue;
      }
      ++pairs;
      onset += std::abs(near->onset_s - r.onset_s) <= near->se->onset_s;
      duration += std::abs(near->duration_s - r.duration_s) <= near->se->duration_s;
      amplitude += std::abs(near->amplitude_m - amp) <= near->se->amplitude_m;
    }
  }
  double share(int n) const { return pairs > 0 ? static_cast<double>(n) / pairs : 0.0; }
};

}  // namespace chaserig::fitting::testing
