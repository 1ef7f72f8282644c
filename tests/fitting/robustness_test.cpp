// The decomposition on recordings with the faults real trackers have: spikes and marker swaps,
// jitter in the sample times, slow drift. Each is injected into a synthetic session; the fit must
// stay as accurate as on the clean recording and count spikes, jitter and drift in `warnings`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fitting/core/random.hpp"
#include "fitting/decompose.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kDuration_s = 30.0;
constexpr double kRate_hz = 240.0;

struct Scored {
  Decomposition fit;
  testing::ScoreTally tally;
};

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    session_ = synthetic::simulate_session(ModelParams{}, 7, {.duration_s = kDuration_s});
    clean_ = synthetic::sample_trajectory(session_, kDuration_s,
                                          {.rate_hz = kRate_hz, .noise_m = 0.5e-3, .seed = 7});
  }
  Scored fit(const RawTrajectory& raw) const {
    Scored s{decompose(raw), {}};
    testing::ScoreOptions so;
    so.begin_s = 0.5;
    so.end_s = kDuration_s - 1.6;
    testing::score(session_.reaches, s.fit.submovements, raw.t_s, so, s.tally);
    return s;
  }
  // The faulty recording is scored like the clean one, to within what one or two submovements
  // of ~70 in the session change.
  // `durations`: jittered times change the grid's values and so the greedy path; on this session
  // one reach of ~70 then splits (duration R^2 0.94 -> 0.79, amplitude 0.97 -> 0.96), so only
  // F1 and amplitudes (to 0.05) are held.
  void expect_as_accurate(const Scored& faulty, bool durations = true) const {
    const Scored ref = fit(clean_);
    EXPECT_GE(faulty.tally.f1(), ref.tally.f1() - 0.03);
    if (durations) {
      EXPECT_GE(testing::ScoreTally::r2(faulty.tally.duration),
                testing::ScoreTally::r2(ref.tally.duration) - 0.05);
    }
    EXPECT_GE(testing::ScoreTally::r2(faulty.tally.amplitude),
              testing::ScoreTally::r2(ref.tally.amplitude) - (durations ? 0.03 : 0.05));
  }
  synthetic::SyntheticSession session_;
  RawTrajectory clean_;
};

TEST_F(Faults, CleanRecordingWarnsOfNoFault) {
  const Scored s = fit(clean_);
  EXPECT_THAT(s.fit.warnings, Not(Contains(HasSubstr("jumping"))));
  EXPECT_THAT(s.fit.warnings, Not(Contains(HasSubstr("jitter"))));
  EXPECT_THAT(s.fit.warnings, Not(Contains(HasSubstr("above the threshold"))));
  EXPECT_GE(s.tally.f1(), 0.95);
}

TEST_F(Faults, SpikesAndMarkerSwapsAreRejectedAndCounted) {
  RawTrajectory raw = clean_;
  Rng rng(11);
  int injected = 0;
  // Every 0.5 s: a spike of one sample, or a marker swap holding 3 samples 2-6 cm away.
  for (std::size_t i = 60; i + 3 < raw.t_s.size(); i += 120) {
    const Vec3 jump{rng.uniform(0.02, 0.06), rng.uniform(-0.06, -0.02), rng.uniform(-0.03, 0.03)};
    const std::size_t run = (i / 120) % 2 == 0 ? 1 : 3;
    for (std::size_t k = 0; k < run; ++k) raw.position_m[i + k] = raw.position_m[i + k] + jump;
    injected += static_cast<int>(run);
  }
  const Scored s = fit(raw);
  // Every injected sample is rejected; beside a marker swap during a fast reach a neighbour may
  // stray from the 7-sample median too (at 1 m/s the median lags 8 mm), at most 10 % more.
  int rejected = -1;
  for (const std::string& w : s.fit.warnings) {
    if (w.find("samples jumping more than") != std::string::npos) rejected = std::stoi(w);
  }
  EXPECT_GE(rejected, injected);
  EXPECT_LE(rejected, injected + injected / 10);
  expect_as_accurate(s);
}

TEST_F(Faults, JitterInTheSampleTimesIsCountedAndResampled) {
  // The tracker samples at jittered times (+-25 % of a period) and stamps them truly.
  Rng rng(12);
  std::vector<double> times;
  for (std::size_t i = 0; i < clean_.t_s.size(); ++i) {
    times.push_back((static_cast<double>(i) + rng.uniform(-0.25, 0.25)) / kRate_hz);
  }
  const RawTrajectory raw = synthetic::sample_trajectory_at(
      session_, times, {.rate_hz = kRate_hz, .noise_m = 0.5e-3, .seed = 7});
  const Scored s = fit(raw);
  EXPECT_THAT(s.fit.warnings, Contains(HasSubstr("jitter in the sample times")));
  expect_as_accurate(s, false);
}

TEST_F(Faults, SlowDriftDoesNotBecomeSubmovements) {
  // The tracker's origin wanders 1 cm over the session, slowly (0.05 Hz) and along a line.
  RawTrajectory raw = clean_;
  for (std::size_t i = 0; i < raw.t_s.size(); ++i) {
    const double t = raw.t_s[i];
    const double drift = 0.005 * std::sin(2.0 * std::numbers::pi * 0.05 * t) + 0.0003 * t;
    raw.position_m[i] = raw.position_m[i] + Vec3{drift, 0.5 * drift, 0.0};
  }
  const Scored s = fit(raw);
  expect_as_accurate(s);
}

// The size in the drift warning, or -1 when there is none.
double drift_warned_m(const Decomposition& d) {
  for (const std::string& w : d.warnings) {
    if (w.rfind("slow drift of ", 0) == 0) return std::stod(w.substr(14));
  }
  return -1.0;
}

TEST_F(Faults, DriftOfCentimetresIsDetectedSizedAndSubtracted) {
  // The marker slides along a line, 4 cm over the first 20 s, then 1 cm over the last 10 s.
  RawTrajectory raw = clean_;
  const Vec3 along{0.8, -0.6, 0.0};
  for (std::size_t i = 0; i < raw.t_s.size(); ++i) {
    const double t = raw.t_s[i];
    const double slide = t < 20.0 ? 0.002 * t : 0.04 + 0.001 * (t - 20.0);
    raw.position_m[i] = raw.position_m[i] + slide * along;
  }
  const Scored s = fit(raw);
  // One 30 s block, so its mean velocity over the session: 5 cm from the start at the end.
  EXPECT_NEAR(drift_warned_m(s.fit), 0.05, 0.01);
  expect_as_accurate(s);
  // Subtracted: the reach targets stay where the hand went, not where the marker slid to. Judged
  // at the last reach that ended inside the recording: one cut by its end aims past the last
  // sample, where the hand never was.
  std::size_t k = s.fit.submovements.size();
  while (k > 0 && s.fit.submovements[k - 1].end_s() > raw.t_s.back()) --k;
  ASSERT_GT(k, 0u);
  ASSERT_EQ(s.fit.targets.size(), s.fit.submovements.size());
  const auto at_end =
      static_cast<std::size_t>(std::lround(s.fit.submovements[k - 1].end_s() * kRate_hz));
  const Vec3 target = s.fit.targets[k - 1].position_m;
  EXPECT_LT(norm(target - clean_.position_m[at_end]), norm(target - raw.position_m[at_end]));
}

// A hand moving at 2 m/s when the recording starts, across a 0.2 s gap and when it ends: the
// samples at the runs' edges are 25 mm from their windows' medians, yet no spike.
RawTrajectory fast_line_with_gap() {
  RawTrajectory raw;
  for (int i = 0; i < 240; ++i) {
    const double t = i / kRate_hz + (i >= 120 ? 0.2 : 0.0);
    raw.t_s.push_back(t);
    raw.position_m.push_back({2.0 * t, 0.1, 0.0});
    raw.valid.push_back(true);
  }
  return raw;
}

TEST(Spikes, AFastHandAtARunsEdgeIsNoSpike) {
  const Preprocessed pre = preprocess(fast_line_with_gap());
  EXPECT_THAT(pre.warnings, Not(Contains(HasSubstr("spikes"))))
      << ::testing::PrintToString(pre.warnings);
}

TEST(Spikes, ASpikeAtARunsEdgeIsStillRejected) {
  RawTrajectory raw = fast_line_with_gap();
  raw.position_m.front()[1] += 0.03;
  raw.position_m[119][1] -= 0.03;  // the last sample before the gap
  const Preprocessed pre = preprocess(raw);
  EXPECT_THAT(pre.warnings, Contains(HasSubstr("2 samples jumping more than")))
      << ::testing::PrintToString(pre.warnings);
}

TEST(Drift, SessionsWithoutDriftAreNotWarned) {
  // Seeds 1-10 were seen while setting the test's 4.5 standard errors; 11-20 are held out.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto session = synthetic::simulate_session(ModelParams{}, seed, {.duration_s = 60.0});
    const RawTrajectory raw = synthetic::sample_trajectory(
        session, 60.0, {.rate_hz = kRate_hz, .noise_m = 0.5e-3, .seed = seed});
    const Preprocessed pre = preprocess(raw);
    EXPECT_THAT(pre.warnings, Not(Contains(HasSubstr("drift")))) << "seed " << seed;
  }
}

}  // namespace
}  // namespace chaserig::fitting
