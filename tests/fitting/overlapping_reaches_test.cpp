// Overlapping reaches where the target jumps back mid-reach: the two reaches partly cancel, and
// the decomposition must fit them as that pair, not as a patchwork of smaller pulses.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace chaserig::fitting
