// The interactive character: its fingertip reaching the target the user clicked or pointed at,
// drawn where the model puts it; a session's targets chased at their times; a path replayed.
#include "stimulus/character_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

fitting::ModelParams exact_model() {  // no jitter: the hand must end on the target
  fitting::ModelParams exact;
  exact.eps_reach_s = 0.0;
  exact.eps_target_h = 0.0;
  exact.eps_target_c_m = 0.0;
  return exact;
}

TEST(CharacterScene, HandChasesTheClickedTarget) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CharacterScene scene(*w, d, exact_model(), 3, clock);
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

TEST(CharacterScene, FingertipFollowsThePointerWithoutAClick) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CharacterScene scene(*w, d, exact_model(), 3, clock);
  ASSERT_TRUE(scene.step());
  // The pointer sweeps right over half a second, then rests.
  for (int k = 0; k < 150; ++k) {
    if (k < 30)
      w->inject({InputEvent::Kind::CursorMove, Key::Other, false, 200.0 + 10.0 * k, 250.0});
    scene.capture_frames(k == 149);
    ASSERT_TRUE(scene.step());
    clock.advance_by(16'666'667);
  }
  EXPECT_GT(scene.targets_shown(), 10);  // one per few millimetres of pointer travel
  const auto rest = d.m_from_px(490.0, 250.0);
  EXPECT_NEAR(scene.hand_m()[0], rest[0], 1e-4);
  EXPECT_NEAR(scene.hand_m()[1], rest[1], 1e-4);
  // The drawn arm is the IK's: its segments keep their lengths.
  const auto& p = scene.pose();
  const fitting::ArmLengths len;
  EXPECT_NEAR(norm(p.elbow - p.shoulder), len.upper_m, 1e-9);
  EXPECT_NEAR(norm(p.wrist - p.elbow), len.fore_m, 1e-9);
  EXPECT_NEAR(norm(p.fingertip - p.wrist), len.hand_m, 1e-9);
  const auto hand = testing::find_colour(scene.last_frame(), CharacterScene::kHandColour);
  ASSERT_TRUE(hand);
  EXPECT_NEAR(hand->centre_px[0], 490.0, 1.0);
  EXPECT_NEAR(hand->centre_px[1], 250.0, 1.0);
}

TEST(CharacterScene, ChasesAScheduleAtItsTimesAndEndsAfterIt) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CharacterOptions o;
  const Point2m a = d.m_from_px(100.0, 100.0), b = d.m_from_px(500.0, 300.0);
  o.schedule = {{0.0, a}, {1.0, b}};
  CharacterScene scene(*w, d, exact_model(), 3, clock, o);
  int frames = 0;
  while (scene.step()) {
    // Past the first reach, before the second target: the hand is on the first.
    if (frames == 55) {
      EXPECT_EQ(scene.targets_shown(), 1);
      EXPECT_NEAR(scene.hand_m()[0], a[0], 1e-4);
      EXPECT_NEAR(scene.hand_m()[1], a[1], 1e-4);
    }
    clock.advance_by(16'666'667);
    ASSERT_LT(++frames, 1000);
  }
  EXPECT_EQ(scene.targets_shown(), 2);
  EXPECT_NEAR(scene.hand_m()[0], b[0], 1e-4);
  EXPECT_NEAR(scene.hand_m()[1], b[1], 1e-4);
  EXPECT_NEAR(frames / 60.0, 3.0, 0.05);  // the last target's onset plus 2 s
}

TEST(CharacterScene, ReplaysARecordedPath) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CharacterOptions o;
  CharacterPath path;
  for (int i = 0; i <= 100; ++i) {  // 1 s along the bottom-left to top-right diagonal
    path.t_s.push_back(0.01 * i);
    path.position_m.push_back({0.01 * i * d.width_m, 0.01 * i * d.height_m, 0.02});
    path.valid.push_back(true);
  }
  o.path = path;
  o.schedule = {{0.0, d.centre_m()}};
  CharacterScene scene(*w, d, exact_model(), 3, clock, o);
  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(scene.step());
    const double t = k * 16'666'667e-9;  // the clock's steps
    EXPECT_NEAR(scene.hand_m()[0], t * d.width_m, 1e-7) << k;
    EXPECT_NEAR(scene.hand_m()[1], t * d.height_m, 1e-7) << k;
    clock.advance_by(16'666'667);
  }
}

}  // namespace
}  // namespace chaserig::stimulus
