// Accuracy of both decomposition methods on synthetic sessions with known submovements: several
// parameter sets, seeds and tracker qualities. Prints one row per condition and method: pooled
// scores, the worst and median over seeds, the Cramér-Rao ceiling of duration R^2, CPU, and how
// many seeds miss the floors, beside how many a maximum-likelihood refit started at the truth
// misses.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "fitting/core/statistics.hpp"
#include "fitting/decompose.hpp"
#include "tests/fitting/accuracy_conditions.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/synthetic_chasing.hpp"
#include "tests/fitting/truth_started_fit.hpp"

namespace {

using namespace chaserig::fitting;

double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct PerSeed {
  std::vector<double> f1, duration, amplitude, speed, ceiling;
};

double worst(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
using chaserig::median;

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::stoi(argv[1]) : 20;
  const double duration_s = argc > 2 ? std::stod(argv[2]) : 60.0;
  // Seeds first_seed .. first_seed + seeds - 1: 1-20 were seen while developing; 21-40 are held
  // out (bench_decompose_accuracy 20 60 21).
  const int first_seed = argc > 3 ? std::stoi(argv[3]) : 1;
  DecomposeOptions base;
  if (argc > 4) base.threshold = std::stod(argv[4]);
  if (argc > 5) base.noise_gain_factor = std::stod(argv[5]);
  if (argc > 6) base.cancellation_weight = std::stod(argv[6]);
  if (argc > 7) base.local_refine_s = std::stod(argv[7]);
  if (argc > 8) base.max_iterations = std::stoi(argv[8]);
  if (argc > 9) base.window_s = std::stod(argv[9]);
  if (argc > 10) base.commit_s = std::stod(argv[10]);
  const std::vector<testing::Condition> conditions = testing::accuracy_conditions();
  // Only rows whose "condition method" contains this (e.g. "vector"), when given.
  const std::string only = argc > 11 ? argv[11] : "";
  if (argc > 12) base.converged_gain_fraction = std::stod(argv[12]);
  std::printf(
      "%d seeds (from %d) x %.0f s per condition; submovements >= 1 cm; match = onset within "
      "40 ms\n"
      "threshold %g, noise gain factor %g, cancellation weight %g, LM converged gain fraction %g\n",
      seeds, first_seed, duration_s, base.threshold, base.noise_gain_factor,
      base.cancellation_weight, base.converged_gain_fraction);
  std::printf(
      "pooled over seeds, then worst / median of the per-seed values; CRB: the duration R^2 of a "
      "fit at the Cramer-Rao bound (median over seeds)\n");
  std::printf(
      "%-20s %-6s %5s %5s %5s %6s %7s %7s %8s %8s %13s %13s %13s %15s %6s %6s %s %s %s %s\n",
      "condition", "method", "TP", "FP", "FN", "F1", "R2 dur", "R2 amp", "R2 speed", "E_norm",
      "F1 w/med", "dur w/med", "amp w/med", "speed w/med", "CRB", "ms/s", "worst dur seed",
      "| below CRB: worst (seed)", "| seeds short of the floors",
      "| of them the truth-started fit");
  for (const testing::Condition& c : conditions) {
    for (Method method : {Method::Vector, Method::Paper}) {
      if ((c.name + " " + method_name(method)).find(only) == std::string::npos) continue;
      testing::ScoreTally tally;
      PerSeed per;
      double cpu = 0.0, e_norm = 0.0;
      int short_of_floors_count = 0, truth_started_short = 0;
      for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
        const auto u_seed = static_cast<std::uint64_t>(seed);
        const synthetic::SyntheticSession s =
            synthetic::simulate_session(c.params, u_seed, {.duration_s = duration_s});
        const RawTrajectory raw = synthetic::sample_trajectory(
            s, duration_s, {.rate_hz = c.rate_hz, .noise_m = c.noise_m, .seed = u_seed});
        DecomposeOptions o = base;
        o.method = method;
        const double t0 = cpu_s();
        const Decomposition d = decompose(raw, o);
        cpu += cpu_s() - t0;
        e_norm += d.e_normalized / seeds;
        testing::ScoreOptions so;
        so.begin_s = 0.5;
        so.end_s = duration_s - 1.6;
        testing::score(s.reaches, d.submovements, raw.t_s, so, tally);
        testing::ScoreTally one;
        testing::score(s.reaches, d.submovements, raw.t_s, so, one);
        per.f1.push_back(one.f1());
        per.duration.push_back(testing::ScoreTally::r2(one.duration));
        per.amplitude.push_back(testing::ScoreTally::r2(one.amplitude));
        per.speed.push_back(testing::ScoreTally::r2(one.speed));
        per.ceiling.push_back(
            testing::duration_r2_ceiling(s.submovements, duration_s, c.rate_hz, c.noise_m, so));
        // A session is limited by its data, not by the search, where even the refit started at
        // the truth misses a floor.
        if (testing::short_of_floors(one, per.ceiling.back(), c.noise_m)) {
          ++short_of_floors_count;
          testing::ScoreTally at_truth;
          testing::score(s.reaches, testing::truth_started_fit(raw, s.submovements), raw.t_s, so,
                         at_truth);
          truth_started_short += testing::short_of_floors(at_truth, per.ceiling.back(), c.noise_m);
        }
      }
      // The 120 Hz criterion is per session: how far each seed's duration R^2 lies below
      // its own session's ceiling, the largest such gap printed last.
      std::vector<double> below_ceiling(per.duration.size());
      for (std::size_t k = 0; k < per.duration.size(); ++k) {
        below_ceiling[k] = per.ceiling[k] - per.duration[k];
      }
      const auto worst_gap = static_cast<std::size_t>(
          std::max_element(below_ceiling.begin(), below_ceiling.end()) - below_ceiling.begin());
      std::printf(
          "%-20s %-6s %5d %5d %5d %6.3f %7.3f %7.3f %8.4f %8.1e %6.3f/%6.3f %6.3f/%6.3f "
          "%6.3f/%6.3f %7.4f/%7.4f %6.3f %6.3f %d | %.3f (%d) | %d | %d\n",
          c.name.c_str(), method_name(method), tally.true_pos, tally.false_pos, tally.false_neg,
          tally.f1(), testing::ScoreTally::r2(tally.duration),
          testing::ScoreTally::r2(tally.amplitude), testing::ScoreTally::r2(tally.speed), e_norm,
          worst(per.f1), median(per.f1), worst(per.duration), median(per.duration),
          worst(per.amplitude), median(per.amplitude), worst(per.speed), median(per.speed),
          median(per.ceiling), 1e3 * cpu / (seeds * duration_s),
          first_seed + static_cast<int>(std::min_element(per.duration.begin(), per.duration.end()) -
                                        per.duration.begin()),
          below_ceiling[worst_gap], first_seed + static_cast<int>(worst_gap), short_of_floors_count,
          truth_started_short);
      std::fflush(stdout);
    }
  }
  return 0;
}
