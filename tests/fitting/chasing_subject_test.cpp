// Every rule of the generative model: reaction delay, a skipped target, superposition mid-reach,
// the corrective reach, jitter bounds, and determinism by seed.
#include "fitting/chasing_subject.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "fitting/core/random.hpp"

namespace chaserig::fitting {
namespace {

ModelParams no_jitter() {
  ModelParams m;
  m.eps_reach_s = 0.0;
  m.eps_target_h = 0.0;
  m.eps_target_c_m = 0.0;
  return m;
}

// The subject forgets ended reaches; a caller that needs the history keeps it from the listener.
std::shared_ptr<std::vector<PlannedReach>> record_reaches(ChasingSubject& s) {
  auto planned = std::make_shared<std::vector<PlannedReach>>();
  s.on_reach_planned([planned](const PlannedReach& r) { planned->push_back(r); });
  return planned;
}

TEST(ChasingSubject, ReachStartsAfterReactionTimeAndLandsOnTarget) {
  ChasingSubject s(no_jitter(), 1, {0, 0, 0});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  s.show_target(0, 1.0, {0.3, 0.0, 0.0});
  EXPECT_EQ(s.position_at(1.0 + 0.155 - 1e-9)[0], 0.0);
  const Vec3 end = s.position_at(10.0);
  ASSERT_EQ(reaches.size(), 1u);
  const auto& r = reaches[0];
  EXPECT_DOUBLE_EQ(r.onset_s, 1.155);
  EXPECT_NEAR(r.duration_s, 0.4008 * 0.3 + 0.3637, 1e-12);
  EXPECT_NEAR(end[0], 0.3, 1e-12);
  EXPECT_FALSE(r.corrective);
}

TEST(ChasingSubject, TargetThatMovesBeforeReactionIsNeverReached) {
  ChasingSubject s(no_jitter(), 1, {0, 0, 0});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  s.show_target(0, 1.0, {0.3, 0.0, 0.0});
  s.show_target(1, 1.1, {0.0, 0.2, 0.0});  // 0.1 s later: before the 0.155 s reaction
  s.advance_to(5.0);
  ASSERT_EQ(reaches.size(), 1u);
  EXPECT_EQ(reaches[0].target_index, 1);
  EXPECT_DOUBLE_EQ(reaches[0].onset_s, 1.1 + 0.155);
}

TEST(ChasingSubject, JumpMidReachSuperposesFromPreviousGoal) {
  ChasingSubject s(no_jitter(), 1, {0, 0, 0});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  s.show_target(0, 0.0, {0.3, 0.0, 0.0});
  s.show_target(1, 0.3, {0.3, 0.2, 0.0});  // first reach runs 0.155..0.639 s
  s.advance_to(0.5);
  ASSERT_EQ(reaches.size(), 2u);
  const auto& second = reaches[1];
  EXPECT_DOUBLE_EQ(second.onset_s, 0.455);
  // Displacement is measured from the previous goal, not from where the hand is.
  EXPECT_NEAR(second.start[0], 0.3, 1e-12);
  EXPECT_NEAR(second.displacement[0], 0.0, 1e-12);
  EXPECT_NEAR(second.displacement[1], 0.2, 1e-12);
  // Mid-overlap the hand is the sum of both running reaches.
  const double t = 0.55;
  const Vec3 expected = reaches[0].offset_at(t) + second.offset_at(t);
  const Vec3 p = s.position_at(t);
  EXPECT_NEAR(p[0], expected[0], 1e-12);
  EXPECT_NEAR(p[1], expected[1], 1e-12);
  EXPECT_NEAR(s.position_at(5.0)[1], 0.2, 1e-12);
}

TEST(ChasingSubject, MissedTargetGetsCorrectiveReach) {
  ModelParams m = no_jitter();
  m.eps_target_c_m = 0.04;  // large goal jitter beyond d: the first reach misses by up to 4 cm
  m.eps_target_h = 0.5;
  ChasingSubject s(m, 3, {0, 0, 0});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  s.show_target(0, 0.0, {0.3, 0.1, 0.0});
  s.advance_to(20.0);
  ASSERT_GE(reaches.size(), 2u);
  const auto& first = reaches[0];
  const auto& corr = reaches[1];
  EXPECT_GT(norm(first.end() - Vec3{0.3, 0.1, 0.0}), m.correction_threshold_m);
  EXPECT_TRUE(corr.corrective);
  EXPECT_EQ(corr.target_index, 0);
  EXPECT_DOUBLE_EQ(corr.onset_s, first.end_s());
  // Corrections converge: the last reach ends within the threshold.
  EXPECT_LE(norm(reaches.back().end() - Vec3{0.3, 0.1, 0.0}), m.correction_threshold_m);
  for (std::size_t i = 1; i < reaches.size(); ++i) EXPECT_TRUE(reaches[i].corrective);
}

TEST(ChasingSubject, NoCorrectionWhenTargetAlreadyMoved) {
  ModelParams m = no_jitter();
  m.eps_target_c_m = 0.04;
  ChasingSubject s(m, 3, {0, 0, 0});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  s.show_target(0, 0.0, {0.3, 0.1, 0.0});
  s.show_target(1, 0.5, {0.1, 0.1, 0.0});  // shown before the first reach ends
  s.advance_to(0.5);
  const double first_end = reaches[0].end_s();
  s.advance_to(first_end + 1e-6);
  for (const auto& r : reaches) EXPECT_FALSE(r.corrective && r.target_index == 0);
}

TEST(ChasingSubject, JitterStaysWithinModelBounds) {
  ModelParams m;  // the paper's values
  ChasingSubject s(m, 11, {0.4, 0.25, 0.02});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  for (int i = 0; i < 200; ++i) s.show_target(i, i * 1.0, {0.1 + 0.003 * i, 0.1 + 0.001 * i, 0.02});
  s.advance_to(300.0);
  int primaries = 0;
  for (const auto& r : reaches) {
    EXPECT_GE(r.duration_s, ChasingSubject::kMinReachDuration_s);
    if (r.corrective) continue;
    ++primaries;
    const Vec3 target{0.1 + 0.003 * r.target_index, 0.1 + 0.001 * r.target_index, 0.02};
    const double l = norm(target - r.start);
    const double nominal = m.reach_duration_s(l);
    EXPECT_LE(std::abs(r.duration_s - nominal), m.eps_reach_s + 1e-12);
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(std::abs(r.end()[k] - target[k]), m.eps_target_m(l) + 1e-12);
  }
  EXPECT_EQ(primaries, 200);
}

TEST(ChasingSubject, DeterministicBySeed) {
  auto run = [](std::uint64_t seed) {
    ChasingSubject s(ModelParams{}, seed, {0, 0, 0});
    const auto history = record_reaches(s);
    const auto& reaches = *history;
    for (int i = 0; i < 20; ++i) s.show_target(i, 0.7 * i, {0.05 * (i % 7), 0.03 * (i % 5), 0.0});
    s.advance_to(20.0);
    return reaches;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].duration_s, b[i].duration_s);
    EXPECT_EQ(a[i].displacement, b[i].displacement);
  }
  EXPECT_NE(a[0].duration_s, c[0].duration_s);
}

TEST(ChasingSubject, ForgettingEndedReachesAndTargetsLeavesPositionsUnchanged) {
  // 20 minutes of the experiment's schedule: the subject keeps only what can still move the
  // hand, yet every position equals the superposition of all the reaches it ever planned.
  ModelParams m;
  m.eps_target_c_m = 0.03;  // misses beyond the threshold: corrections keep old targets alive
  ChasingSubject s(m, 5, {0.44, 0.25, 0.02});
  const auto history = record_reaches(s);
  const auto& reaches = *history;
  Rng rng(9);
  double next_onset_s = 0.2;
  int shown = 0;
  std::size_t most_running = 0;
  for (int k = 0; k < 1200 * 250; ++k) {
    const double t = k / 250.0;
    for (; next_onset_s <= t; next_onset_s += rng.uniform(0.1, 1.6)) {
      s.show_target(shown++, next_onset_s,
                    {rng.uniform(0.05, 0.83), rng.uniform(0.05, 0.45), 0.02});
    }
    const Vec3 p = s.position_at(t);
    most_running = std::max(most_running, s.running_reaches().size());
    if (k % 97 != 0) continue;
    const Vec3 all = hand_position(reaches, {0.44, 0.25, 0.02}, t);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], all[c], 1e-12) << "t=" << t;
  }
  ASSERT_GT(reaches.size(), 1000u);
  EXPECT_GT(std::count_if(reaches.begin(), reaches.end(), [](auto& r) { return r.corrective; }),
            50);
  EXPECT_LE(most_running, 8u);
}

TEST(ChasingSubject, RejectsTimeGoingBackwards) {
  ChasingSubject s(ModelParams{}, 1, {0, 0, 0});
  s.advance_to(2.0);
  EXPECT_THROW(s.advance_to(1.0), std::invalid_argument);
  s.show_target(0, 1.0, {0, 0, 0});
  EXPECT_THROW(s.show_target(1, 0.5, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::fitting
