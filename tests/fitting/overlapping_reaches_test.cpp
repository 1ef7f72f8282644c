// Overlapping reaches where the target jumps back mid-reach: the two reaches partly cancel, and
// the decomposition must fit them as that pair, not as a patchwork of smaller pulses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/decompose.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

// The paper's subject, 240 Hz and 0.5 mm: seed 3 holds a target jump back at 6.9 s (reaches of
// 0.63 and 0.49 m, 0.22 s apart) that the fit with the cancellation penalty alone patched with
// five small pulses (duration R^2 0.79 over 60 s); seed 5 one at 46-47 s.
TEST(OverlappingReaches, CancellingPairsFromTargetJumpsAreRecovered) {
  for (const std::uint64_t seed : {3u, 5u}) {
    constexpr double kDuration_s = 60.0;
    const synthetic::SyntheticSession s =
        synthetic::simulate_session(ModelParams{}, seed, {.duration_s = kDuration_s});
    const RawTrajectory raw = synthetic::sample_trajectory(
        s, kDuration_s, {.rate_hz = 240, .noise_m = 0.5e-3, .seed = seed});
    const Decomposition d = decompose(raw);
    testing::ScoreOptions so;
    so.begin_s = 0.5;
    so.end_s = kDuration_s - 1.6;
    testing::ScoreTally tally;
    testing::score(s.reaches, d.submovements, raw.t_s, so, tally);
    const double duration = testing::ScoreTally::r2(tally.duration);
    const double amplitude = testing::ScoreTally::r2(tally.amplitude);
    std::printf("seed %d: F1 %.3f duration R^2 %.3f amplitude R^2 %.3f\n", static_cast<int>(seed),
                tally.f1(), duration, amplitude);
    EXPECT_GE(tally.f1(), 0.99) << "seed " << seed;
    EXPECT_GE(duration, 0.98) << "seed " << seed;
    EXPECT_GE(amplitude, 0.99) << "seed " << seed;
  }
}

// A sluggish subject (a 0.6 s/m, b 0.45 s, eps_reach 0.15 s), seed 17 at 240 Hz and 0.5 mm: three
// long reaches at 44.8-45.3 s (0.75, 0.65 and 0.88 s), each overlapping the next, in similar
// directions. The greedy fit settled the first short (0.49 s) with the second split in two
// pulses; merged into one over both spans, it fits them as the three reaches they are.
TEST(OverlappingReaches, RunsOfLongReachesAreNotSplit) {
  constexpr std::uint64_t kSeed = 17;
  constexpr double kDuration_s = 60.0;
  ModelParams sluggish;
  sluggish.t_reaction_s = 0.20;
  sluggish.reach_a_s_per_m = 0.60;
  sluggish.reach_b_s = 0.45;
  sluggish.eps_reach_s = 0.15;
  sluggish.eps_target_h = 0.4;
  sluggish.eps_target_c_m = 0.05;
  sluggish.eps_target_d_m = 0.08;
  const synthetic::SyntheticSession s =
      synthetic::simulate_session(sluggish, kSeed, {.duration_s = kDuration_s});
  const RawTrajectory raw = synthetic::sample_trajectory(
      s, kDuration_s, {.rate_hz = 240, .noise_m = 0.5e-3, .seed = kSeed});
  const Decomposition d = decompose(raw);
  int checked = 0;
  for (const PlannedReach& r : s.reaches) {
    if (r.onset_s < 44.5 || r.onset_s > 45.5 || norm(r.displacement) < 0.01) continue;
    ++checked;
    const Submovement* nearest = nullptr;
    for (const Submovement& m : d.submovements) {
      if (nearest == nullptr ||
          std::abs(m.onset_s - r.onset_s) < std::abs(nearest->onset_s - r.onset_s)) {
        nearest = &m;
      }
    }
    ASSERT_NE(nearest, nullptr);
    EXPECT_NEAR(nearest->onset_s, r.onset_s, 0.04) << "reach at " << r.onset_s;
    EXPECT_NEAR(nearest->duration_s, r.duration_s, 0.03) << "reach at " << r.onset_s;
    EXPECT_NEAR(nearest->amplitude_m, norm(r.displacement), 0.01) << "reach at " << r.onset_s;
  }
  EXPECT_EQ(checked, 3);
}

}  // namespace
}  // namespace chaserig::fitting
