// Accuracy of both decomposition methods on synthetic sessions with known submovements: several
// parameter sets, seeds and tracker qualities. Prints one table row per condition and method.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "fitting/decompose.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace {

using namespace chaserig::fitting;

struct Condition {
  std::string name;
  ModelParams params;
  double rate_hz, noise_m;
};

ModelParams params(double t_reaction, double a, double b, double eps_reach, double h, double c,
                   double d) {
  ModelParams m;
  m.t_reaction_s = t_reaction;
  m.reach_a_s_per_m = a;
  m.reach_b_s = b;
  m.eps_reach_s = eps_reach;
  m.eps_target_h = h;
  m.eps_target_c_m = c;
  m.eps_target_d_m = d;
  return m;
}

double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::stoi(argv[1]) : 3;
  const double duration_s = argc > 2 ? std::stod(argv[2]) : 60.0;
  // Seeds first_seed .. first_seed + seeds - 1: develop on 1-10, check on 11-20 as held-out data.
  const int first_seed = argc > 3 ? std::stoi(argv[3]) : 1;
  DecomposeOptions base;
  if (argc > 4) base.threshold = std::stod(argv[4]);
  if (argc > 5) base.noise_gain_factor = std::stod(argv[5]);
  if (argc > 6) base.cancellation_weight = std::stod(argv[6]);
  if (argc > 7) base.local_refine_s = std::stod(argv[7]);
  if (argc > 8) base.max_iterations = std::stoi(argv[8]);
  if (argc > 9) base.window_s = std::stod(argv[9]);
  if (argc > 10) base.commit_s = std::stod(argv[10]);
  const ModelParams paper;
  const ModelParams fast = params(0.12, 0.30, 0.25, 0.06, 0.3, 0.03, 0.05);
  const ModelParams slow = params(0.22, 0.60, 0.45, 0.20, 0.6, 0.08, 0.10);
  const ModelParams precise = params(0.18, 0.45, 0.30, 0.10, 0.2, 0.02, 0.04);
  const std::vector<Condition> conditions = {
      {"paper 240Hz 0.5mm", paper, 240, 0.5e-3}, {"fast 240Hz 0.5mm", fast, 240, 0.5e-3},
      {"slow 240Hz 0.5mm", slow, 240, 0.5e-3},   {"precise 240Hz 0.5mm", precise, 240, 0.5e-3},
      {"paper 120Hz 1mm", paper, 120, 1e-3},     {"fast 120Hz 1mm", fast, 120, 1e-3},
      {"paper 250Hz 0.3mm", paper, 250, 0.3e-3}, {"slow 250Hz 0.3mm", slow, 250, 0.3e-3},
  };
  std::printf(
      "%d seeds (from %d) x %.0f s per condition; submovements >= 1 cm; match = onset within "
      "40 ms\n"
      "threshold %g, noise gain factor %g, cancellation weight %g\n",
      seeds, first_seed, duration_s, base.threshold, base.noise_gain_factor,
      base.cancellation_weight);
  std::printf("%-22s %-6s %5s %5s %5s %6s %8s %8s %8s %9s %7s\n", "condition", "method", "TP", "FP",
              "FN", "F1", "R2 dur", "R2 amp", "R2 speed", "E_norm", "ms/s");
  for (const Condition& c : conditions) {
    for (Method method : {Method::Vector, Method::Paper}) {
      testing::ScoreTally tally;
      double cpu = 0.0, e_norm = 0.0;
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
      }
      std::printf("%-22s %-6s %5d %5d %5d %6.3f %8.3f %8.3f %8.4f %9.2e %7.3f\n", c.name.c_str(),
                  method_name(method), tally.true_pos, tally.false_pos, tally.false_neg, tally.f1(),
                  testing::ScoreTally::r2(tally.duration), testing::ScoreTally::r2(tally.amplitude),
                  testing::ScoreTally::r2(tally.speed), e_norm, 1e3 * cpu / (seeds * duration_s));
      std::fflush(stdout);
    }
  }
  return 0;
}
