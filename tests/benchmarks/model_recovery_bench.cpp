// Model recovery benchmark: 10-minute sessions from the generative model with known parameters,
// matched and fitted, printing true vs recovered parameters (ground truth and perturbed input).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fitting/model_fit.hpp"
#include "parameter_sets.hpp"
#include "synthetic_chasing.hpp"

using namespace chaserig::fitting;

namespace {

struct Row {
  const char* name;
  double ModelParams::*field;
  double scale;  // printed in ms or mm where that reads better
  const char* unit;
};

const Row kRows[] = {
    {"t_reaction", &ModelParams::t_reaction_s, 1e3, "ms"},
    {"a", &ModelParams::reach_a_s_per_m, 1.0, "s/m"},
    {"b", &ModelParams::reach_b_s, 1e3, "ms"},
    {"eps_reach", &ModelParams::eps_reach_s, 1e3, "ms"},
    {"h", &ModelParams::eps_target_h, 1.0, ""},
    {"c", &ModelParams::eps_target_c_m, 1e3, "mm"},
    {"d", &ModelParams::eps_target_d_m, 1e3, "mm"},
    {"corr_thr", &ModelParams::correction_threshold_m, 1e3, "mm"},
};

}  // namespace

int main(int argc, char** argv) {
  // Usage: bench_model_recovery [SEEDS] [least-squares]: the second argument fits T_reach by
  // least squares instead of the default uniform likelihood.
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const bool least_squares = argc > 2 && std::string(argv[2]) == "least-squares";
  std::printf(
      "Model recovery from 10-minute sessions, %d seeds per set; worst |error| over seeds\n"
      "(relative, or absolute in ms for t_reaction). 'truth': the reaches as submovements;\n"
      "'perturbed': onsets/durations +-10 ms, goals +-1 mm, 30%% of <1.5 cm missed, "
      "0.1/s spurious,\n5%% of >10 cm split in two.\n\n",
      seeds);
  for (const auto& set : synthetic::recovery_parameter_sets()) {
    for (int perturbed = 0; perturbed < 2; ++perturbed) {
      std::vector<ModelFit> fits;
      double fit_s = 0.0;  // wall time of matching and fitting, not of simulating
      for (int s = 0; s < seeds; ++s) {
        const auto session = synthetic::simulate_session(set.params, 1000 + s);
        SessionInput in{session.submovements, session.stimuli};
        FitOptions options;
        if (least_squares) options.reach.method = ReachLawMethod::kLeastSquares;
        if (perturbed) {
          in.submovements = synthetic::perturb(session.submovements, 77 + s).submovements;
          options.reach.duration_noise_s = 0.01 * std::sqrt(2.0);
          options.target.endpoint_noise_m = 0.001;
        }
        const auto t0 = std::chrono::steady_clock::now();
        fits.push_back(fit_model({in}, {}, options));
        fit_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      std::printf("%-15s %-9s  %-10s %9s %9s %9s %9s\n", set.name.c_str(),
                  perturbed ? "perturbed" : "truth", "param", "true", "mean", "min", "max");
      for (const Row& row : kRows) {
        const double truth = set.params.*row.field;
        double sum = 0, lo = 1e300, hi = -1e300, worst = 0;
        for (const auto& f : fits) {
          const double v = f.params.*row.field;
          sum += v;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          const double err = row.field == &ModelParams::t_reaction_s ? std::abs(v - truth) * 1e3
                                                                     : std::abs(v / truth - 1);
          worst = std::max(worst, err);
        }
        const bool ms = row.field == &ModelParams::t_reaction_s;
        std::printf("%27s %-4s %9.3f %9.3f %9.3f %9.3f  worst %s%.1f%s\n", row.name, row.unit,
                    truth * row.scale, sum / seeds * row.scale, lo * row.scale, hi * row.scale,
                    ms ? "" : "", ms ? worst : worst * 100, ms ? " ms" : " %");
      }
      double r2 = 0;
      int n_sub = 0, n_prim = 0, n_corr = 0, n_reach = 0, n_stim = 0;
      for (const auto& f : fits) {
        r2 += f.reach_r2;
        n_sub += f.n_submovements;
        n_prim += f.n_primary_reaches;
        n_corr += f.n_corrective;
        n_reach += f.n_reached;
        n_stim += f.n_stimuli;
      }
      std::printf(
          "%27s      r2 %.3f; per session: %d submovements, %d/%d stimuli reached, %d "
          "primaries fitted, %d corrective; match+fit %.1f ms\n\n",
          "", r2 / seeds, n_sub / seeds, n_reach / seeds, n_stim / seeds, n_prim / seeds,
          n_corr / seeds, fit_s / seeds * 1e3);
    }
  }
  return 0;
}
