// The decomposition on inputs with a known answer: a noiseless reach, two overlapping reaches in
// different directions, a synthetic session; and clear errors for input without movement.
#include "fitting/decompose.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fitting/core/random.hpp"
#include "fitting/min_jerk.hpp"
#include "tests/fitting/accuracy_conditions.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/parameter_sets.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

RawTrajectory sample_reaches(const std::vector<MinJerkReach>& reaches, Vec3 start,
                             double duration_s, double rate_hz, double noise_m,
                             std::uint64_t seed = 1) {
  Rng rng(seed);
  RawTrajectory r;
  for (double t = 0.0; t < duration_s; t += 1.0 / rate_hz) {
    Vec3 p = start;
    for (const auto& m : reaches) p = p + m.offset_at(t);
    if (noise_m > 0.0) {
      for (double& c : p) c += rng.normal(0.0, noise_m);
    }
    r.t_s.push_back(t);
    r.position_m.push_back(p);
  }
  return r;
}

MinJerkReach reach(double onset_s, double duration_s, Vec3 displacement) {
  MinJerkReach m;
  m.onset_s = onset_s;
  m.duration_s = duration_s;
  m.displacement = displacement;
  return m;
}

std::vector<Submovement> at_least(const std::vector<Submovement>& all, double amplitude_m) {
  std::vector<Submovement> out;
  for (const auto& m : all) {
    if (m.amplitude_m >= amplitude_m) out.push_back(m);
  }
  return out;
}

TEST(Decompose, NoiselessSingleReachIsRecoveredExactly) {
  const Vec3 start{0.4, 0.25, 0.02};
  const RawTrajectory raw =
      sample_reaches({reach(0.7, 0.45, {0.25, -0.1, 0.0})}, start, 2.0, 240.0, 0.0);
  for (Method method : {Method::Vector, Method::Paper}) {
    DecomposeOptions o;
    o.method = method;
    const Decomposition d = decompose(raw, o);
    const auto big = at_least(d.submovements, 0.01);
    ASSERT_EQ(big.size(), 1u) << method_name(method);
    EXPECT_NEAR(big[0].onset_s, 0.7, 1e-3) << method_name(method);
    EXPECT_NEAR(big[0].duration_s, 0.45, 1e-3) << method_name(method);
    EXPECT_NEAR(big[0].displacement_m[0], 0.25, 1e-3) << method_name(method);
    EXPECT_NEAR(big[0].displacement_m[1], -0.1, 1e-3) << method_name(method);
    EXPECT_NEAR(big[0].start_m[0], start[0], 1e-3) << method_name(method);
    EXPECT_NEAR(d.targets.back().position_m[0], 0.65, 1e-3) << method_name(method);
    EXPECT_LE(d.e_normalized, o.threshold);
  }
}

TEST(Decompose, VectorMethodSeparatesOverlappingReachesInDifferentDirections) {
  // The second reach starts while the first is at full speed, at right angles to it: their
  // speeds do not add, so only a fit of the velocity vector can take them apart.
  const RawTrajectory raw =
      sample_reaches({reach(0.5, 0.5, {0.2, 0.0, 0.0}), reach(0.75, 0.45, {0.0, 0.15, 0.0})},
                     {0.3, 0.2, 0.02}, 2.5, 240.0, 0.2e-3);
  const Decomposition d = decompose(raw);
  const auto big = at_least(d.submovements, 0.01);
  ASSERT_EQ(big.size(), 2u);
  EXPECT_NEAR(big[0].onset_s, 0.5, 0.01);
  EXPECT_NEAR(big[0].duration_s, 0.5, 0.01);
  EXPECT_NEAR(big[0].displacement_m[0], 0.2, 0.003);
  EXPECT_NEAR(big[0].displacement_m[1], 0.0, 0.003);
  EXPECT_NEAR(big[1].onset_s, 0.75, 0.01);
  EXPECT_NEAR(big[1].duration_s, 0.45, 0.01);
  EXPECT_NEAR(big[1].displacement_m[0], 0.0, 0.003);
  EXPECT_NEAR(big[1].displacement_m[1], 0.15, 0.003);
}

TEST(Decompose, SyntheticSessionIsFittedBelowTheThresholdAndMatchesTruth) {
  constexpr double kDuration_s = 20.0;
  const synthetic::SyntheticSession s =
      synthetic::simulate_session(ModelParams{}, 5, {.duration_s = kDuration_s});
  // A noise floor below the default window threshold.
  const RawTrajectory raw =
      synthetic::sample_trajectory(s, kDuration_s, {.noise_m = 0.2e-3, .seed = 5});
  const Decomposition d = decompose(raw);
  EXPECT_LE(d.e_normalized, DecomposeOptions{}.window_threshold);
  testing::ScoreOptions so;
  so.begin_s = 0.5;
  so.end_s = kDuration_s - 1.6;
  testing::ScoreTally tally;
  testing::score(s.reaches, d.submovements, raw.t_s, so, tally);
  EXPECT_GE(tally.f1(), 0.95);
  // Seeds 1-8 of this session give F1 and amplitude R^2 of 1.00 except seed 3 (F1 0.94, R^2
  // 0.79): where the target jumps back, a reach and the one undoing it 0.2 s later nearly cancel
  // and the fit settles on smaller pulses, a known local minimum (see bench_decompose_accuracy).
  EXPECT_GE(testing::ScoreTally::r2(tally.amplitude), 0.8);
  EXPECT_GE(testing::ScoreTally::r2(tally.speed), 0.99);
  // Submovements come in onset order, each starting where the previous one aimed: each start
  // is re-anchored to the measured hand, so consecutive targets agree to the fit's precision
  // and the chain of targets cannot drift over a session.
  for (std::size_t k = 1; k < d.submovements.size(); ++k) {
    EXPECT_LE(d.submovements[k - 1].onset_s, d.submovements[k].onset_s);
    const Vec3 gap = d.submovements[k].start_m - d.submovements[k - 1].end_m();
    EXPECT_LT(norm(gap), 2e-3);
  }
  ASSERT_EQ(d.targets.size(), d.submovements.size());
}

// What `chaserig fit` reads back from a recording: times written to the microsecond. Fitted on
// the exact rate's grid, they fit as the exact times do; on a grid drifting against them
// (239.98 Hz, from the median step) the noise was estimated at 0.3 mm, every window then sat at
// three times it, and the greedy added pulses for noise.
TEST(Decompose, TimesWrittenToTheMicrosecondAreFittedAsExactOnes) {
  constexpr double kDuration_s = 60.0;
  const synthetic::SyntheticSession s =
      synthetic::simulate_session(ModelParams{}, 7, {.duration_s = kDuration_s});
  const RawTrajectory exact = synthetic::sample_trajectory(s, kDuration_s, {.seed = 7});
  RawTrajectory written = exact;
  for (double& t : written.t_s) t = std::round(t * 1e6) / 1e6;
  testing::ScoreOptions so;
  so.begin_s = 0.5;
  so.end_s = kDuration_s - 1.6;
  testing::ScoreTally exact_tally, written_tally;
  const Decomposition e = decompose(exact);
  const Decomposition w = decompose(written);
  testing::score(s.reaches, e.submovements, exact.t_s, so, exact_tally);
  testing::score(s.reaches, w.submovements, written.t_s, so, written_tally);
  EXPECT_NEAR(w.position_noise_m, 0.5e-3, 0.02e-3);
  EXPECT_NEAR(w.position_noise_m, e.position_noise_m, 0.005e-3);
  EXPECT_GE(written_tally.f1(), exact_tally.f1() - 0.002);
  EXPECT_GE(testing::ScoreTally::r2(written_tally.duration),
            testing::ScoreTally::r2(exact_tally.duration) - 0.002);
  EXPECT_GE(testing::ScoreTally::r2(written_tally.amplitude),
            testing::ScoreTally::r2(exact_tally.amplitude) - 0.002);
}

// The velocity fits run on a grid of at least velocity_fit_rate_hz: every third sample at 240
// and 250 Hz, every fourth at 360, all of them at 120 Hz and below, and all for the paper's
// speed fit, whose corners at reversals are not band-limited.
TEST(Decompose, VelocityFitsRunOnAGridOfAtLeastTheirRate) {
  DecomposeOptions o;
  EXPECT_EQ(velocity_fit_stride(o, 240.0), 3u);
  EXPECT_EQ(velocity_fit_stride(o, 1.0 / (1.0 / 250.0)), 3u);
  EXPECT_EQ(velocity_fit_stride(o, 360.0), 4u);
  EXPECT_EQ(velocity_fit_stride(o, 1.0 / (1.0 / 160.0)), 2u);
  EXPECT_EQ(velocity_fit_stride(o, 120.0), 1u);
  EXPECT_EQ(velocity_fit_stride(o, 100.0), 1u);
  o.velocity_fit_rate_hz = 0.0;
  EXPECT_EQ(velocity_fit_stride(o, 240.0), 1u);
  o.velocity_fit_rate_hz = 80.0;
  o.method = Method::Paper;
  EXPECT_EQ(velocity_fit_stride(o, 240.0), 1u);
}

// Low-passed at 10 Hz, the velocities hold nothing an 80 Hz grid misses: fitted on every third
// sample, sessions of three subjects come out as on every sample, the noise test scaled to the
// grid (a pulse must gain as much against the noise on it), and the grid is recorded.
TEST(Decompose, ThinnedVelocityGridFitsAsEverySampleDoes) {
  constexpr double kDuration_s = 60.0;
  const std::vector<std::pair<ModelParams, std::uint64_t>> subjects = {
      {ModelParams{}, 3}, {ModelParams{}, 11}, {testing::subjects::steep(), 4}};
  for (const auto& [params, seed] : subjects) {
    const synthetic::SyntheticSession s =
        synthetic::simulate_session(params, seed, {.duration_s = kDuration_s});
    const RawTrajectory raw = synthetic::sample_trajectory(s, kDuration_s, {.seed = seed});
    DecomposeOptions every;
    every.velocity_fit_rate_hz = 0.0;
    const Decomposition full = decompose(raw, every);
    const Decomposition thin = decompose(raw);
    EXPECT_NEAR(full.velocity_fit_rate_hz, 240.0, 1e-6);
    EXPECT_NEAR(thin.velocity_fit_rate_hz, 80.0, 1e-6);
    testing::ScoreOptions so;
    so.begin_s = 0.5;
    so.end_s = kDuration_s - 1.6;
    testing::ScoreTally full_tally, thin_tally;
    testing::score(s.reaches, full.submovements, raw.t_s, so, full_tally);
    testing::score(s.reaches, thin.submovements, raw.t_s, so, thin_tally);
    EXPECT_NEAR(thin.e_normalized, full.e_normalized, 0.1 * full.e_normalized) << "seed " << seed;
    EXPECT_GE(thin_tally.f1(), 0.99) << "seed " << seed;
    EXPECT_NEAR(static_cast<double>(thin.submovements.size()),
                static_cast<double>(full.submovements.size()),
                0.02 * static_cast<double>(full.submovements.size()))
        << "seed " << seed;
    EXPECT_GE(testing::ScoreTally::r2(thin_tally.duration),
              testing::ScoreTally::r2(full_tally.duration) - 0.01)
        << "seed " << seed;
    EXPECT_GE(testing::ScoreTally::r2(thin_tally.amplitude),
              testing::ScoreTally::r2(full_tally.amplitude) - 0.005)
        << "seed " << seed;
  }
}

TEST(Decompose, InputWithoutMovementIsAClearError) {
  const RawTrajectory still = sample_reaches({}, {0.4, 0.2, 0.02}, 3.0, 240.0, 0.1e-3);
  EXPECT_THAT([&] { decompose(still); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("no movement")));
  RawTrajectory all_nan = still;
  for (Vec3& p : all_nan.position_m) p[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { decompose(all_nan); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("too short")));
  DecomposeOptions bad;
  bad.min_duration_s = 0.0;
  EXPECT_THROW(decompose(still, bad), std::invalid_argument);
}

TEST(Decompose, BatchFitsEachTrajectoryAndReportsErrorsPerItem) {
  const RawTrajectory moving =
      sample_reaches({reach(0.5, 0.4, {0.1, 0.05, 0.0})}, {0.3, 0.2, 0.02}, 1.5, 240.0, 0.0);
  RawTrajectory backwards = moving;
  backwards.t_s[10] = -1.0;
  const auto out = decompose_batch({moving, backwards, moving}, {}, 2);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].error.empty());
  EXPECT_THAT(out[1].error, ::testing::HasSubstr("backwards"));
  ASSERT_EQ(out[2].result.submovements.size(), out[0].result.submovements.size());
  EXPECT_EQ(out[2].result.submovements[0].onset_s, out[0].result.submovements[0].onset_s);
}

}  // namespace
}  // namespace chaserig::fitting
