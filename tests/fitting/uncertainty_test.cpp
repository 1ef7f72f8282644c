// Standard errors of the decomposition against the simulator's truth: about 68 % of true
// onsets, durations and amplitudes lie within one standard error of the fit; the bound of a
// known answer shrinks with the noise as it must.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/decompose.hpp"
#include "fitting/submovement_uncertainty.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

TEST(StandardErrors, ScaleWithTheNoiseAndShrinkWithTheRate) {
  Segment seg;
  seg.dt_s = 1.0 / 240.0;
  seg.position_m.resize(480);
  Submovement m;
  m.onset_s = 0.5;
  m.duration_s = 0.5;
  m.displacement_m = {0.2, 0.0, 0.0};
  m.amplitude_m = 0.2;
  const StandardErrors one = cramer_rao_bound(seg, {m}, 1e-3)[0];
  const StandardErrors half = cramer_rao_bound(seg, {m}, 0.5e-3)[0];
  EXPECT_NEAR(half.duration_s, 0.5 * one.duration_s, 1e-12);
  EXPECT_NEAR(half.amplitude_m, 0.5 * one.amplitude_m, 1e-12);
  // A 20 cm reach under 1 mm of noise at 240 Hz: timings to a few ms, amplitude to ~0.1 mm.
  EXPECT_GT(one.onset_s, 1e-4);
  EXPECT_LT(one.onset_s, 5e-3);
  EXPECT_LT(one.amplitude_m, 1e-3);
  Segment slow = seg;
  slow.dt_s = 1.0 / 120.0;
  slow.position_m.resize(240);
  EXPECT_NEAR(cramer_rao_bound(slow, {m}, 1e-3)[0].duration_s, std::sqrt(2.0) * one.duration_s,
              0.02 * one.duration_s);
}

// Coverage over 4 sessions of 60 s (~500 matched reaches of at least 1 cm): the fraction of
// truths within one SE has a binomial spread of sqrt(0.68 * 0.32 / 500) = 0.021, so 3 spreads
// give 0.62-0.74. The fit's own errors (a split reach, a neighbour the fit merged) add misses
// the noise model does not know of, so the band is widened below to 0.58; a fraction above 0.80
// would mean the errors are inflated.
TEST(StandardErrors, CoverTheSimulatorsTruthAboutTwoThirdsOfTheTime) {
  testing::SeCoverage coverage;
  testing::ScoreOptions so;
  so.begin_s = 0.5;
  so.end_s = 58.4;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const synthetic::SyntheticSession s =
        synthetic::simulate_session(ModelParams{}, seed, {.duration_s = 60.0});
    const RawTrajectory raw =
        synthetic::sample_trajectory(s, 60.0, {.rate_hz = 240.0, .noise_m = 0.5e-3, .seed = seed});
    coverage.add(s.reaches, decompose(raw).submovements, so);
  }
  const int n = coverage.pairs;
  ASSERT_GE(n, 400);
  const double onset = coverage.share(coverage.onset);
  const double duration = coverage.share(coverage.duration);
  const double amplitude = coverage.share(coverage.amplitude);
  std::printf("%d reaches: within 1 SE onset %.3f duration %.3f amplitude %.3f\n", n, onset,
              duration, amplitude);
  for (double f : {onset, duration, amplitude}) {
    EXPECT_GE(f, 0.58);
    EXPECT_LE(f, 0.80);
  }
}

}  // namespace
}  // namespace chaserig::fitting
