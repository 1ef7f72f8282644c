// The benchmarks' truth-started refit against the Cramér-Rao bound: a maximum-likelihood fit that
// starts at the truth must scatter about it as the bound says, or it is no ceiling.
#include "tests/fitting/truth_started_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/submovement_uncertainty.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

TEST(TruthStartedFit, ScattersAboutTheTruthAsTheCramerRaoBoundSays) {
  int n = 0, onset = 0, duration = 0, moved = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const synthetic::SyntheticSession s =
        synthetic::simulate_session(ModelParams{}, seed, {.duration_s = 60.0});
    const RawTrajectory raw =
        synthetic::sample_trajectory(s, 60.0, {.rate_hz = 120.0, .noise_m = 1e-3, .seed = seed});
    Segment grid;
    grid.dt_s = 1.0 / 120.0;
    grid.position_m.resize(60 * 120);
    const std::vector<StandardErrors> crb = cramer_rao_bound(grid, s.submovements, 1e-3);
    const std::vector<Submovement> fit = testing::truth_started_fit(raw, s.submovements);
    ASSERT_EQ(fit.size(), s.submovements.size());
    for (std::size_t k = 0; k < fit.size(); ++k) {
      const Submovement& truth = s.submovements[k];
      if (truth.amplitude_m < 0.01 || truth.onset_s < 1.0 || truth.end_s() > 59.0) continue;
      ++n;
      moved += fit[k].duration_s != truth.duration_s;
      onset += std::abs(fit[k].onset_s - truth.onset_s) <= crb[k].onset_s;
      duration += std::abs(fit[k].duration_s - truth.duration_s) <= crb[k].duration_s;
    }
  }
  ASSERT_GE(n, 300);
  EXPECT_EQ(moved, n);
  const auto frac = [&](int k) { return static_cast<double>(k) / n; };
  std::printf("%d submovements: within one bound onset %.3f duration %.3f\n", n, frac(onset),
              frac(duration));
  for (double f : {frac(onset), frac(duration)}) {
    EXPECT_GE(f, 0.58);
    EXPECT_LE(f, 0.80);
  }
}

}  // namespace
}  // namespace chaserig::fitting
