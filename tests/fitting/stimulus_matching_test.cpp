// Stimulus matching: each rule on hand-made submovements (primary, correction, skipped target,
// via point, drift, superposition), then against the generative model's ground truth, clean and
// perturbed as a decomposition would perturb it.
#include "fitting/stimulus_matching.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fitting/core/statistics.hpp"
#include "synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

// A chain of submovements: each starts where the previous one ended.
class Chain {
 public:
  explicit Chain(Vec3 start) : at_(start) {}
  Chain& to(double onset_s, double duration_s, Vec3 goal) {
    Submovement s;
    s.onset_s = onset_s;
    s.duration_s = duration_s;
    s.start_m = at_;
    s.displacement_m = goal - at_;
    s.amplitude_m = norm(s.displacement_m);
    s.peak_speed_mps = 1.875 * s.amplitude_m / duration_s;
    subs_.push_back(s);
    at_ = goal;
    return *this;
  }
  std::vector<Submovement>& subs() { return subs_; }

 private:
  Vec3 at_;
  std::vector<Submovement> subs_;
};

MatchOptions xy() {
  MatchOptions o;
  o.depth = TargetDepth::kScreenXY;
  return o;
}

TEST(StimulusMatching, PrimaryAndCorrectionServeTheShownTarget) {
  Chain c({0, 0, 0});
  c.to(1.16, 0.5, {0.28, 0.02, 0}).to(1.66, 0.3, {0.3, 0.0, 0});
  const std::vector<Stimulus> stimuli{{7, 1.0, {0.3, 0.0, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  ASSERT_EQ(m.stimuli.size(), 1u);
  const auto& s = m.stimuli[0];
  ASSERT_TRUE(s.reached());
  EXPECT_NEAR(*s.reaction_time_s(), 0.16, 1e-12);
  EXPECT_NEAR(s.primary->distance_m, 0.3, 1e-12);
  EXPECT_NEAR(s.primary->duration_s(), 0.5, 1e-12);
  EXPECT_NEAR(s.primary->error_m[0], -0.02, 1e-12);
  EXPECT_NEAR(s.primary->error_m[1], 0.02, 1e-12);
  ASSERT_EQ(s.n_corrective(), 1);
  EXPECT_NEAR(s.corrections[0].distance_m, std::hypot(0.02, 0.02), 1e-12);
  EXPECT_EQ(c.subs()[0].stimulus, 7);
  EXPECT_EQ(c.subs()[1].stimulus, 7);
  EXPECT_EQ(m.n_unassigned, 0);
  EXPECT_EQ(m.error_axes, 2);
}

TEST(StimulusMatching, TargetThatMovedBeforeTheReactionIsNeverReached) {
  Chain c({0, 0, 0});
  c.to(1.255, 0.45, {0.0, 0.2, 0});  // 0.155 s after stimulus 1, only 0.255 s after stimulus 0
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}, {1, 1.1, {0.0, 0.2, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  EXPECT_FALSE(m.stimuli[0].reached());
  EXPECT_FALSE(m.stimuli[0].reaction_time_s().has_value());
  ASSERT_TRUE(m.stimuli[1].reached());
  EXPECT_NEAR(*m.stimuli[1].reaction_time_s(), 0.155, 1e-12);
}

TEST(StimulusMatching, NoReachBeforeTheMinimumReactionTime) {
  Chain c({0, 0, 0});
  c.to(1.05, 0.45, {0.3, 0, 0});  // 50 ms after the stimulus: not a reaction to it
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  EXPECT_FALSE(m.stimuli[0].reached());
  EXPECT_FALSE(c.subs()[0].stimulus.has_value());
  EXPECT_EQ(m.n_unassigned, 1);
}

TEST(StimulusMatching, OverlappingSubmovementsAreOneReachWithAViaPoint) {
  Chain c({0, 0, 0});
  // A curved reach: out to a via point, and a second pulse starting mid-way to the target.
  c.to(1.2, 0.4, {0.15, 0.08, 0}).to(1.4, 0.4, {0.3, 0.0, 0});
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  const auto& s = m.stimuli[0];
  ASSERT_TRUE(s.reached());
  EXPECT_EQ(s.n_corrective(), 0);
  EXPECT_EQ(s.primary->n_via_points(), 1);
  EXPECT_NEAR(s.primary->duration_s(), 0.6, 1e-12);
  EXPECT_NEAR(norm(s.primary->error_m), 0.0, 1e-12);
}

TEST(StimulusMatching, CorrectionStartingWithinToleranceOfTheEndIsACorrection) {
  Chain c({0, 0, 0});
  c.to(1.2, 0.5, {0.27, 0.0, 0}).to(1.67, 0.3, {0.3, 0.0, 0});  // 30 ms before the end
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  EXPECT_EQ(m.stimuli[0].n_corrective(), 1);
  EXPECT_EQ(m.stimuli[0].primary->n_via_points(), 0);
}

TEST(StimulusMatching, DriftBeforeThePrimaryAndMovesAwayServeNothing) {
  Chain c({0, 0, 0});
  c.to(1.1, 0.1, {0.008, 0.0, 0})        // drift toward the target, far too small for a primary
      .to(1.25, 0.5, {0.29, 0.0, 0})     // the primary
      .to(1.8, 0.2, {0.28, -0.02, 0})    // heads away from the target
      .to(2.1, 0.1, {0.282, -0.02, 0});  // 2 mm: below the minimum amplitude
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  const auto& s = m.stimuli[0];
  ASSERT_TRUE(s.reached());
  EXPECT_NEAR(*s.reaction_time_s(), 0.25, 1e-12);
  EXPECT_NEAR(s.primary->distance_m, 0.3 - 0.008, 1e-12);
  EXPECT_EQ(s.n_corrective(), 0);
  EXPECT_FALSE(c.subs()[0].stimulus.has_value());
  EXPECT_EQ(c.subs()[1].stimulus, 0);
  EXPECT_FALSE(c.subs()[2].stimulus.has_value());
  EXPECT_FALSE(c.subs()[3].stimulus.has_value());
  EXPECT_EQ(m.n_unassigned, 3);
}

TEST(StimulusMatching, SuperposedReachesToAJumpingTargetAreMeasuredFromThePreviousGoal) {
  Chain c({0, 0, 0});
  // Target 1 appears while the reach to target 0 runs; its reach starts from target 0's goal.
  c.to(0.155, 0.48, {0.3, 0.0, 0}).to(0.455, 0.44, {0.3, 0.2, 0});
  const std::vector<Stimulus> stimuli{{0, 0.0, {0.3, 0, 0}}, {1, 0.3, {0.3, 0.2, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli, xy());
  ASSERT_TRUE(m.stimuli[0].reached());
  ASSERT_TRUE(m.stimuli[1].reached());
  EXPECT_EQ(m.stimuli[0].primary->n_via_points(), 0);
  EXPECT_NEAR(m.stimuli[1].primary->distance_m, 0.2, 1e-12);
  EXPECT_NEAR(*m.stimuli[1].reaction_time_s(), 0.155, 1e-12);
}

TEST(StimulusMatching, HoverPlaneLiftsTargetsToTheMedianHandHeight) {
  Chain c({0, 0, 0.03});
  c.to(1.2, 0.5, {0.3, 0.0, 0.03}).to(2.2, 0.5, {0.0, 0.2, 0.04}).to(3.2, 0.5, {0.3, 0.2, 0.03});
  const std::vector<Stimulus> stimuli{
      {0, 1.0, {0.3, 0, 0}}, {1, 2.0, {0.0, 0.2, 0}}, {2, 3.0, {0.3, 0.2, 0}}};
  const auto m = match_stimuli(c.subs(), stimuli);
  EXPECT_DOUBLE_EQ(m.target_z_m, 0.03);
  EXPECT_EQ(m.error_axes, 3);
  EXPECT_NEAR(m.stimuli[1].primary->error_m[2], 0.01, 1e-12);
  EXPECT_NEAR(m.stimuli[0].primary->distance_m, 0.3, 1e-12);
  MatchOptions fixed;
  fixed.hover_z_m = 0.0;
  EXPECT_NEAR(match_stimuli(c.subs(), stimuli, fixed).stimuli[0].primary->error_m[2], 0.03, 1e-12);
}

TEST(StimulusMatching, RejectsUnsortedOrNonFiniteInput) {
  Chain c({0, 0, 0});
  c.to(2.0, 0.5, {0.3, 0, 0}).to(1.0, 0.5, {0, 0, 0});
  const std::vector<Stimulus> stimuli{{0, 1.0, {0.3, 0, 0}}};
  EXPECT_THAT([&] { match_stimuli(c.subs(), stimuli); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("submovement 1")));
  std::vector<Submovement> one{c.subs()[0]};
  one[0].duration_s = NAN;
  EXPECT_THROW(match_stimuli(one, stimuli), std::runtime_error);
  const std::vector<Stimulus> unsorted{{0, 2.0, {0.3, 0, 0}}, {1, 1.0, {0.3, 0, 0}}};
  std::vector<Submovement> none;
  EXPECT_THAT([&] { match_stimuli(none, unsorted); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("stimulus 1")));
}

// Ground truth from the generative model: the reaches' own targets and correction flags.
class MatchingGroundTruth : public ::testing::Test {
 protected:
  static ModelParams sloppy() {
    ModelParams p;  // large misses: many corrections, some reaches ending past the target
    p.eps_target_c_m = 0.07;
    p.eps_target_d_m = 0.08;
    p.eps_target_h = 0.6;
    return p;
  }
  void SetUp() override { session_ = synthetic::simulate_session(sloppy(), 21); }
  synthetic::SyntheticSession session_;
};

TEST_F(MatchingGroundTruth, EveryTrueReachServesItsTargetAndCorrectionsAreRecognised) {
  auto subs = session_.submovements;
  const auto m = match_stimuli(subs, session_.stimuli);
  std::map<int, int> true_corrections;
  std::map<int, bool> truly_reached;
  int mismatched = 0;
  for (std::size_t j = 0; j < subs.size(); ++j) {
    const auto& r = session_.reaches[j];
    truly_reached[r.target_index] = true;
    if (r.corrective) ++true_corrections[r.target_index];
    if (subs[j].stimulus != r.target_index) ++mismatched;
  }
  // A sloppy reach to a near target can end behind its start and serve nothing: allow 0.5 %.
  EXPECT_LE(mismatched, static_cast<int>(subs.size()) / 200) << "of " << subs.size();
  int skipped = 0, wrong_reached = 0, wrong_corrections = 0;
  for (const auto& s : m.stimuli) {
    skipped += truly_reached[s.index] ? 0 : 1;
    wrong_reached += s.reached() != truly_reached[s.index] ? 1 : 0;
    wrong_corrections += s.n_corrective() != true_corrections[s.index] ? 1 : 0;
  }
  EXPECT_GT(skipped, 10);  // the schedule does skip targets
  EXPECT_EQ(wrong_reached, 0);
  EXPECT_LE(wrong_corrections, static_cast<int>(m.stimuli.size()) / 200);
  EXPECT_NEAR(m.target_z_m, 0.02, 0.003);
  int wrong_rt = 0;
  for (const auto& s : m.stimuli) {
    if (s.reached() && std::abs(*s.reaction_time_s() - 0.155) > 1e-9) ++wrong_rt;
  }
  EXPECT_LE(wrong_rt, static_cast<int>(m.stimuli.size()) / 200);
}

TEST_F(MatchingGroundTruth, PerturbedSubmovementsStillMatch) {
  const auto perturbed = synthetic::perturb(session_.submovements, 5);
  auto subs = perturbed.submovements;
  const auto m = match_stimuli(subs, session_.stimuli);
  int large = 0, large_wrong = 0;
  for (std::size_t j = 0; j < subs.size(); ++j) {
    const int src = perturbed.source[j];
    if (src < 0 || session_.submovements[src].amplitude_m < 0.01) continue;
    ++large;
    if (subs[j].stimulus != session_.reaches[src].target_index) ++large_wrong;
  }
  EXPECT_LE(large_wrong, large / 100) << "of " << large;  // >= 99 % of reaches of 1 cm or more
  std::map<int, bool> truly_reached;
  for (const auto& r : session_.reaches) truly_reached[r.target_index] = true;
  int wrong_reached = 0;
  for (const auto& s : m.stimuli) wrong_reached += s.reached() != truly_reached[s.index] ? 1 : 0;
  EXPECT_LE(wrong_reached, static_cast<int>(m.stimuli.size()) / 100);
  std::vector<double> rt;
  for (const auto& s : m.stimuli) {
    if (s.reached()) rt.push_back(*s.reaction_time_s());
  }
  EXPECT_NEAR(median(rt), 0.155, 0.003);
}

}  // namespace
}  // namespace chaserig::fitting
