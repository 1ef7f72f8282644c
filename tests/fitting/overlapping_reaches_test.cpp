// Overlapping reaches where the target jumps back mid-reach: the two reaches partly cancel, and
// the decomposition must fit them as that pair, not as a patchwork of smaller pulses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/decompose.hpp"
#include "tests/fitting/accuracy_conditions.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/parameter_sets.hpp"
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

// Decomposes 60 s of the subject (240 Hz and 0.5 mm unless given) and checks each reach of at least
// 1 cm with its onset in [from, to]: the fitted submovement nearest in onset lies within 40 ms and
// has the reach's duration and amplitude within the tolerances. Returns how many were checked.
int expect_reaches_recovered(const ModelParams& params, std::uint64_t seed, double from_s,
                             double to_s, double duration_tol_s, double amplitude_tol_m,
                             double rate_hz = 240.0, double noise_m = 0.5e-3,
                             const DecomposeOptions& options = {}) {
  constexpr double kDuration_s = 60.0;
  const synthetic::SyntheticSession s =
      synthetic::simulate_session(params, seed, {.duration_s = kDuration_s});
  const RawTrajectory raw = synthetic::sample_trajectory(
      s, kDuration_s, {.rate_hz = rate_hz, .noise_m = noise_m, .seed = seed});
  const Decomposition d = decompose(raw, options);
  int checked = 0;
  for (const PlannedReach& r : s.reaches) {
    if (r.onset_s < from_s || r.onset_s > to_s || norm(r.displacement) < 0.01) continue;
    ++checked;
    const Submovement* nearest = nullptr;
    for (const Submovement& m : d.submovements) {
      if (nearest == nullptr ||
          std::abs(m.onset_s - r.onset_s) < std::abs(nearest->onset_s - r.onset_s)) {
        nearest = &m;
      }
    }
    if (nearest == nullptr) {
      ADD_FAILURE() << "no submovements";
      break;
    }
    EXPECT_NEAR(nearest->onset_s, r.onset_s, 0.04) << "reach at " << r.onset_s;
    EXPECT_NEAR(nearest->duration_s, r.duration_s, duration_tol_s) << "reach at " << r.onset_s;
    EXPECT_NEAR(nearest->amplitude_m, norm(r.displacement), amplitude_tol_m)
        << "reach at " << r.onset_s;
  }
  return checked;
}

// A sluggish subject (a 0.6 s/m, b 0.45 s, eps_reach 0.15 s), seed 17: three long reaches at
// 44.8-45.3 s (0.75, 0.65 and 0.88 s), each overlapping the next. The greedy fit settled the
// first short (0.49 s, a quarter of a second off) with the second split in two pulses in one
// direction; merged into one over both spans, the run is fitted as its three reaches. The
// session is fitted on every sample, the grid the case was found on: on the default 80 Hz grid
// the search takes another path there and settles the first two reaches, out and back, as two
// pulses each way at the noise (0.13 m out for 0.35), a failure of the search the benchmark
// counts among those short of the floors (README: The ceiling).
TEST(OverlappingReaches, RunsOfLongReachesAreNotSplit) {
  const ModelParams sluggish = testing::subjects::sluggish();
  DecomposeOptions every_sample;
  every_sample.velocity_fit_rate_hz = 0.0;
  EXPECT_EQ(
      expect_reaches_recovered(sluggish, 17, 44.5, 45.5, 0.05, 0.08, 240.0, 0.5e-3, every_sample),
      3);
}

// A steep subject (a 0.6 s/m, b 0.2 s), seed 12: a 0.81 m reach at 45.44 s (0.72 s) whose target
// jumps back 0.2 s later, so a 0.11 m correction reverses its end: the hand's whole movement
// around it spans only 0.77 m. The bound on pulses larger than the movement refused it, and the
// fit patched it with six pulses (0.33 s for the reach); the bound now allows what a reversed
// reach hides.
TEST(OverlappingReaches, AReachReversedBeforeItEndsKeepsItsAmplitude) {
  const ModelParams steep = testing::subjects::steep();
  EXPECT_EQ(expect_reaches_recovered(steep, 12, 45.3, 46.0, 0.03, 0.01), 3);
}

// A correction whose tail runs under the next, larger reach can be fitted too long, trading
// displacement with that reach for the same error. A flat subject (b 0.45 s, a 0.2 s/m), seed 18:
// a 1.5 cm correction of 0.55 s at 31.16 s, 0.26 s before a 0.29 m reach, was fitted as 0.82 s and
// 2.7 cm by the refit without the cancellation term, 4e-5 lower in error where a pulse must gain
// 5e-3. A sluggish subject at 100 Hz, seed 10: a 1.5 cm correction of 0.45 s at 4.23 s, followed
// by a 0.8 cm one, was fitted as 3.7 cm over 0.8 s against a pulse in the opposite direction.
TEST(OverlappingReaches, CorrectionsBeforeALargerOrOppositeReachAreNotStretched) {
  const ModelParams flat = testing::subjects::flat();
  EXPECT_EQ(expect_reaches_recovered(flat, 18, 31.0, 31.5, 0.05, 0.003), 2);
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 10, 4.1, 4.3, 0.08, 0.003, 100.0), 1);
  // Seed 7: reaches of 0.6 and 0.5 s at 10.41 and 10.75 s, the first fitted as 0.87 s and twice
  // its amplitude, cancelled by an opposite pulse between them.
  EXPECT_EQ(expect_reaches_recovered(flat, 7, 10.3, 10.8, 0.03, 0.005), 2);
}

// A quick subject (a 0.2 s/m, b 0.2 s) at 360 Hz, seed 34: reaches of 0.22-0.31 s reversing one
// another at 26.55-27.31 s. The search with the cancellation term stopped there at 220 times the
// noise's error (a 0.14 m pulse of 0.72 s patching three reaches); the fit without the term, at
// 3.8 times the noise, was refused for not reaching twice the noise.
TEST(OverlappingReaches, ARunOfReversalsFarFromTheNoiseIsRefitted) {
  const ModelParams quick = testing::subjects::quick();
  EXPECT_EQ(expect_reaches_recovered(quick, 34, 26.5, 27.0, 0.02, 0.003, 360.0), 3);
}

// The paper's subject, seed 13: reaches of 0.32 m out and straight back 0.18 s apart at 20.29 s.
// A move of the search with the cancellation term found the pair (stretching the first) and the
// term refused it; the refit without the term settled in a patchwork of four pulses (the first
// reach 0.32 s long, the second missed). That move's candidate now stands in for the refit.
TEST(OverlappingReaches, AReversalFoundUnderTheCancellationTermIsKept) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 13, 20.2, 20.5, 0.02, 0.02), 2);
}

// A sluggish subject, seed 20: reaches of 0.47 m and 0.62 m out and back at 37.40 and 37.75 s. The
// fit without the cancellation term explains the window to the noise, but the second reach is
// larger than the movement around it and the bound refused it; the penalised fit, at twice the
// noise, split the first. The bound now gives way to a fit at the noise where the other is not.
TEST(OverlappingReaches, ABoundedFitFarFromTheNoiseGivesWayToOneAtIt) {
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 20, 37.3, 37.8, 0.02, 0.01), 2);
}

// A stretched correction and the one it was are often within one pulse's noise gain of each other
// in the velocities; the positions tell them apart. The paper's subject at 120 Hz / 1 mm, seed
// 15: a 1.7 cm correction of 0.36 s at 18.86 s, 0.17 s before a 33 cm reach in its direction, was
// stretched to 0.74 s and 5.8 cm, 0.003 lower in velocity error where min_gain is 0.02 (duration
// R^2 of the session 0.90). A sluggish subject, seed 20: a 7.6 cm correction of 0.63 s at 18.36 s
// needs its stretch, which gains as little (0.001 where min_gain is 0.005).
TEST(OverlappingReaches, CloseStretchesAreDecidedByThePositions) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 15, 18.8, 18.9, 0.05, 0.005, 120.0, 1e-3), 1);
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 20, 18.3, 18.4, 0.03, 0.005), 1);
}

// A sluggish subject, seed 22: a 0.57 m reach at 47.27 s, reversed by a 0.81 m one 0.26 s later,
// itself reversed by a 0.45 m one at 48.03 s. The hand never travels the middle reach: the whole
// minute spans only 0.78 m. The fit without the cancellation term found all three at the noise,
// but the bound refused any pulse larger than the segment's movement, and the penalised fit
// patched them at 7 times the noise (the first 0.47 s long, the middle one 0.58 m). The segment's
// bound now allows what a reversed reach hides, as the local one does.
TEST(OverlappingReaches, AReversedReachLargerThanTheWholeMovementIsKept) {
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 22, 47.2, 48.1, 0.02, 0.01), 3);
}

// A slow subject (a 0.6 s/m, b 0.45 s, eps_reach 0.2 s), seed 33: reaches of 0.92 m (1.15 s) and
// 0.80 m out and back at 29.39 and 29.67 s. The fit without the cancellation term found the pair
// at 1.05 times the noise; the penalised fit patched it with four pulses (the first 0.70 s and
// 0.27 m long) at 1.46 times the noise, close enough that the bound on pulses larger than the
// movement around them held. A fit at the noise with the lower noise-penalised error now keeps
// its pair wherever the penalised fit is.
TEST(OverlappingReaches, APairAtTheNoiseBeatsAPatchworkNearIt) {
  const ModelParams slow = testing::subjects::slow();
  EXPECT_EQ(expect_reaches_recovered(slow, 33, 29.3, 29.7, 0.02, 0.01), 2);
}

// A sluggish subject, seed 22: corrections of 6.7 and 10 cm at 13.59 and 13.97 s after a 0.48 m
// reach, then four reaches and a 4 cm correction at 15.34 s. The search with the cancellation
// term refused that correction while a patchwork at 13.5 s still cancelled, and never seeded it
// again: the window stayed at 17 times the noise. The refit without the term, from the carried
// pulses, reached the noise but with a 0.26 m pulse of 1 s cancelled by a 10 cm one at 13.5 s.
// The penalised fit, continued without the term, adds the correction and keeps the rest.
TEST(OverlappingReaches, APenalisedFitStoppedShortIsContinuedWithoutTheTerm) {
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 22, 13.5, 15.4, 0.02, 0.01), 6);
}

// The paper's subject, seed 20: reaches of 0.42, 0.30 and 0.54 m reversing one another at 45.35,
// 45.52 and 45.74 s. The window from 42 s fitted them at the noise without the cancellation term
// and carried them on; the next window's penalised search refitted them as two pulses that
// overlap too little to count as a run, at 40 times the noise, and so was never refitted without
// the term. A penalised fit the term steered to far from the noise now is.
TEST(OverlappingReaches, ACarriedPairRefittedFarFromTheNoiseIsRefittedWithoutTheTerm) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 20, 45.3, 45.8, 0.02, 0.01), 3);
}

// The paper's subject, seed 95: reaches of 0.50 m out and 0.39 m back 0.2 s apart at 57.58 s, in
// the last window of a 60 s recording. The fit without the cancellation term found them at the
// noise, but was refused because a 2.5 cm reach at 59.79 s runs past the recording's end; the
// penalised fit, at 250 times the noise, ended with a 1.5 s pulse (duration R^2 of the session
// 0.14). Only a cut pulse that overlaps an opposed one now refuses the refit.
TEST(OverlappingReaches, APulseCutByTheEndApartFromThePairDoesNotRefuseTheRefit) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 95, 57.3, 57.8, 0.02, 0.01), 3);
}

// A slow subject, seed 20: a 0.84 s reach of 0.47 m at 8.78 s with a 0.43 s one of 0.11 m
// starting under it at 9.04 s and ending near its end. The fit settled them the other way round,
// staggered: 0.49 s and 0.11 m at 8.78 s, then 0.77 s and 0.25 m at 8.86 s, at the noise. Tried
// nested, the long one spanning both and the short one ending where the long one did, they are
// the pair, one pulse's noise gain lower.
TEST(OverlappingReaches, AStaggeredPairIsTriedNested) {
  const ModelParams slow = testing::subjects::slow();
  EXPECT_EQ(expect_reaches_recovered(slow, 20, 8.7, 9.1, 0.03, 0.05), 2);
}

// A fast subject (the benchmark's: a 0.30 s/m, b 0.25 s) at 120 Hz and 1 mm, seed 10: a 2.1 cm
// reach of 0.31 s at 42.62 s settled as two collinear pieces end to end (0.9 cm of 0.17 s and
// 1.1 cm of 0.13 s, overlapping by 0.05 s), one pulse's noise gain below the single pulse in the
// velocities. Touching collinear pulses are now tried merged, and where the velocities cannot
// tell them apart the positions decide.
TEST(OverlappingReaches, ACollinearReachSplitEndToEndIsMerged) {
  const ModelParams fast = testing::subjects::fast();
  EXPECT_EQ(expect_reaches_recovered(fast, 10, 42.3, 43.0, 0.03, 0.005, 120.0, 1e-3), 3);
}

// Two reaches in nearly one direction, the first stretched over both and the second left small
// and turned aside (fitting/overlap_moves.cpp, shrink_overlapping): the paper's subject at 120 Hz
// and 1 mm, seed 75, reaches of 0.45 and 0.46 s 0.2 s apart at 6.88 s fitted as 0.71 s and 13 cm,
// then 6.5 cm; the fast subject, seed 59, reaches of 25 and 33 cm 0.14 s apart at 26.05 s fitted
// as 0.50 s and 46 cm, then 15 cm. The first is now tried shorter whatever the sizes.
TEST(OverlappingReaches, AReachStretchedOverTheNextInItsDirectionIsShortened) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 75, 6.8, 7.6, 0.03, 0.01, 120.0, 1e-3), 3);
  const ModelParams fast = testing::subjects::fast();
  EXPECT_EQ(expect_reaches_recovered(fast, 59, 26.0, 26.3, 0.03, 0.01, 120.0, 1e-3), 2);
}

// Reversals fitted as pieces in each reach's direction are merged into their pairs: a sluggish
// subject (a 0.60 s/m, b 0.45 s) at 240 Hz and 0.5 mm, seed 17, reaches of 0.35 m out and 0.54 m
// back 0.21 s apart at 44.83 s (pieces of 4.5 and 8 cm out, 5 and 27 cm back); the slow subject,
// seed 19, 0.64 m out and 0.59 m back 0.29 s apart at 50.40 s (0.33 m out, three pieces back).
TEST(OverlappingReaches, AReversalFittedAsPiecesIsMergedIntoItsPair) {
  const ModelParams sluggish = testing::subjects::sluggish();
  EXPECT_EQ(expect_reaches_recovered(sluggish, 17, 44.8, 45.1, 0.02, 0.01), 2);
  const ModelParams slow = testing::subjects::slow();
  EXPECT_EQ(expect_reaches_recovered(slow, 19, 50.3, 50.7, 0.02, 0.01), 2);
}

// The paper's subject at 250 Hz and 0.3 mm, seed 79: reaches of 0.58 and 0.50 s in similar
// directions at 55.79 and 56.10 s, after a 5 cm one at 55.59 s. Every fit, with the cancellation
// term or without, settled them as a 1.03 s pulse from 55.59 s over the first two and four
// patches; the fit without the term, at 1.4 times the noise, now regrows the long pulse and its
// patches from fresh seeds. The paper's subject at 240 Hz, seed 35: a 0.74 m reach reversed by a
// 0.30 m one 0.16 s later at 20.98 s, fitted as a 1.02 s pulse from 20.77 s and eight patches.
TEST(OverlappingReaches, ALongPulsePatchedByNestedOnesIsRegrown) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 79, 55.5, 56.2, 0.02, 0.01, 250.0, 0.3e-3), 3);
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 35, 20.8, 21.2, 0.02, 0.01), 3);
}

// The paper's subject at 120 Hz and 1 mm, seed 79: reaches of 5, 28 and 24 cm of 0.5-0.6 s in
// one direction at 55.59-56.10 s, and of 47 and 14 cm 0.29 s apart at 52.29 s, each run fitted
// as one long pulse (1.13 and 0.75 s) and its patches. Regrown from seeds the run grew into one
// long pulse again; spread evenly over the long pulse's span, as many pulses find the reaches.
TEST(OverlappingReaches, ARunOfReachesFittedAsOneLongPulseIsSplitEvenly) {
  const double rate_hz = 120.0, noise_m = 1e-3;
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 79, 55.5, 56.2, 0.06, 0.025, rate_hz, noise_m),
            3);
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 79, 52.2, 52.6, 0.06, 0.025, rate_hz, noise_m),
            2);
}

// The paper's subject, seed 36: reaches of 0.43 and 0.47 s in one direction 0.18 s apart at
// 23.37 s, fitted by the penalised search as one 0.69 s pulse with a patch at 23.90 s, its window
// a few times the noise's error from it: too close to be refitted without the cancellation term
// at 10 times, where the refit regrows the long pulse as the two reaches.
TEST(OverlappingReaches, ASteeredFitAFewTimesTheNoiseIsRefittedWithoutTheTerm) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 36, 23.3, 23.6, 0.02, 0.01), 2);
}

// The paper's subject at 120 Hz and 1 mm, seed 28: reaches of 0.34 m out and 0.17 m back 0.17 s
// apart at 45.15 s, patched by the penalised search with a 1.33 s pulse at between 2 and 3 times
// the noise's error, are refitted without the term from twice it.
TEST(OverlappingReaches, ASteeredFitTwiceTheNoiseIsRefittedWithoutTheTerm) {
  EXPECT_EQ(expect_reaches_recovered(ModelParams{}, 28, 45.1, 45.8, 0.02, 0.01, 120.0, 1e-3), 3);
}

}  // namespace
}  // namespace chaserig::fitting
