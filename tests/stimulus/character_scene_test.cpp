// The interactive character: the arm's kinematics, and its hand reaching the target the user
// clicked, drawn where the model puts it.
#include "stimulus/character_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

TEST(CharacterScene, ArmPoseKeepsLinkLengthsAndReachesTheHand) {
  const Point2m s{0.4, 0.0};
  for (const Point2m h : {Point2m{0.1, 0.3}, Point2m{0.7, 0.45}, Point2m{0.45, 0.05}}) {
    const ArmPose p = arm_pose(s, 0.35, 0.3, h);
    EXPECT_NEAR(std::hypot(p.elbow[0] - s[0], p.elbow[1] - s[1]), 0.35, 1e-9);
    EXPECT_NEAR(std::hypot(p.hand[0] - p.elbow[0], p.hand[1] - p.elbow[1]), 0.3, 1e-9);
    EXPECT_NEAR(p.hand[0], h[0], 1e-9);
    EXPECT_NEAR(p.hand[1], h[1], 1e-9);
  }
  const ArmPose far = arm_pose(s, 0.35, 0.3, {2.0, 0.0});  // out of reach: stretched toward it
  EXPECT_NEAR(far.hand[0], 0.4 + 0.65, 1e-6);
}

TEST(CharacterScene, HandChasesTheClickedTarget) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  fitting::ModelParams exact;  // no jitter: the hand must end on the target
  exact.eps_reach_s = 0.0;
  exact.eps_target_h = 0.0;
  exact.eps_target_c_m = 0.0;
  acquisition::ManualClock clock;
  CharacterScene scene(*w, d, exact, 3, clock);
  ASSERT_TRUE(scene.step());
  w->inject({InputEvent::Kind::MouseButton, Key::Other, true, 500.0, 100.0});
  for (int k = 0; k < 90; ++k) {
    scene.capture_frames(k == 89);
    ASSERT_TRUE(scene.step());
    clock.advance_by(16'666'667);
  }
  const auto target = d.m_from_px(500.0, 100.0);
  EXPECT_EQ(scene.targets_shown(), 1);
  EXPECT_NEAR(scene.hand_m()[0], target[0], 1e-4);
  EXPECT_NEAR(scene.hand_m()[1], target[1], 1e-4);
  const auto hand = testing::find_colour(scene.last_frame(), CharacterScene::kHandColour);
  ASSERT_TRUE(hand);
  EXPECT_NEAR(hand->centre_px[0], 500.0, 1.0);
  EXPECT_NEAR(hand->centre_px[1], 100.0, 1.0);
  w->inject({InputEvent::Kind::Key, Key::Escape, true});
  EXPECT_FALSE(scene.step());
}

}  // namespace
}  // namespace chaserig::stimulus
