// The window presenter under a private Xvfb with Mesa: pixels read back where the maths says,
// onsets stamped at flips in schedule order, operator input through injected events.
#include "stimulus/window_presenter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

namespace acq = acquisition;
using testing::find_colour;
using testing::open_test_window;

constexpr Rgb kRed{255, 0, 0};
constexpr acq::TimeNs kFrameNs = 16'666'667;  // the manual clock's 60 Hz "refresh"

struct Rig {
  acq::ManualClock clock{1'000'000'000};
  std::unique_ptr<WindowPresenter> presenter;
};

// A 640x360 window; `targets` gives positions as fractions of the display, one per 0.1 s.
std::unique_ptr<Rig> make_rig(const std::vector<std::array<double, 2>>& targets,
                              WindowPresenterOptions o = {}) {
  auto rig = std::make_unique<Rig>();
  auto window = open_test_window();
  const calibration::DisplayGeometry d = window_display(*window, std::nullopt, "");
  std::vector<ScheduledTarget> schedule;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    schedule.push_back({static_cast<int>(k), 0.1 * static_cast<double>(k), 0.1,
                        targets[k][0] * d.width_m, targets[k][1] * d.height_m});
  }
  o.intro = false;
  o.target_colour = kRed;
  o.target_diameter_mm = 10.0;
  rig->presenter = std::make_unique<WindowPresenter>(std::move(window), d, schedule, o, rig->clock);
  rig->presenter->capture_frames(true);
  rig->presenter->start(rig->clock.now());
  return rig;
}

TEST(WindowPresenter, TargetCentreLandsOnItsPixelForManyPositions) {
  const std::vector<std::array<double, 2>> where = {{0.5, 0.5},  {0.1, 0.1},       {0.9, 0.2},
                                                    {0.2, 0.85}, {0.8731, 0.6172}, {0.333, 0.41}};
  auto rig = make_rig(where);
  WindowPresenter& p = *rig->presenter;
  const calibration::DisplayGeometry& d = p.display();
  const double r_px = 10.0 * 1e-3 / 2 * d.width_px / d.width_m;
  for (std::size_t k = 0; k < where.size(); ++k) {
    p.update(rig->clock.now());
    const auto onsets = p.take_onsets();
    ASSERT_EQ(onsets.size(), 1u);
    const auto expected = d.px_from_m(where[k][0] * d.width_m, where[k][1] * d.height_m);
    EXPECT_NEAR(onsets[0].px_x, expected[0], 1e-9);
    const auto blob = find_colour(p.last_frame(), kRed);
    ASSERT_TRUE(blob) << "target " << k << " not drawn";
    EXPECT_NEAR(blob->centre_px[0], expected[0], 1.0) << "target " << k;
    EXPECT_NEAR(blob->centre_px[1], expected[1], 1.0) << "target " << k;
    // The disc's area says its diameter is the configured 10 mm.
    EXPECT_NEAR(static_cast<double>(blob->pixels), std::numbers::pi * r_px * r_px,
                0.03 * std::numbers::pi * r_px * r_px);
    rig->clock.advance_by(100'000'000);
  }
}

TEST(WindowPresenter, OnsetsAreStampedAtTheirFlipsInScheduleOrder) {
  auto window = open_test_window();
  const calibration::DisplayGeometry d = window_display(*window, std::nullopt, "");
  ScheduleOptions so;
  so.seed = 11;
  so.margin_m = 0.02;
  so.max_interval_s = 0.4;  // 25 targets in a few seconds of frames
  const auto schedule = generate_schedule(so, d, 25, std::nullopt);
  acq::ManualClock clock(5'000'000'000);
  WindowPresenterOptions o;
  o.intro = false;
  WindowPresenter p(std::move(window), d, schedule, o, clock);
  const acq::TimeNs t0 = clock.now();
  p.start(t0);
  std::vector<Onset> onsets;
  std::int64_t frames = 0;
  while (clock.now() - t0 < acq::ns_from_seconds(schedule_end_s(schedule))) {
    p.update(clock.now());
    ++frames;
    for (const auto& o2 : p.take_onsets()) onsets.push_back(o2);
    clock.advance_by(kFrameNs);
  }
  ASSERT_EQ(onsets.size(), schedule.size());
  for (std::size_t k = 0; k < onsets.size(); ++k) {
    EXPECT_EQ(onsets[k].index, schedule[k].index);
    ASSERT_TRUE(onsets[k].frame);
    // The first frame at or after the scheduled onset shows it, and is stamped with that flip.
    const auto due = acq::ns_from_seconds(schedule[k].onset_s);
    const std::int64_t frame = (due + kFrameNs - 1) / kFrameNs;
    EXPECT_EQ(*onsets[k].frame, frame) << "target " << k;
    EXPECT_EQ(onsets[k].time_ns, t0 + frame * kFrameNs) << "target " << k;
    EXPECT_EQ(p.frame_log().flips()[static_cast<std::size_t>(frame)].time_ns, onsets[k].time_ns);
    if (k > 0) {
      EXPECT_GT(*onsets[k].frame, *onsets[k - 1].frame);
    }
  }
  EXPECT_EQ(static_cast<std::int64_t>(p.frame_log().flips().size()), frames);
  EXPECT_EQ(p.frame_log().dropped_frames(), 0);
  EXPECT_NEAR(p.frame_log().measured_refresh_hz(), 60.0, 1e-3);
  // The simulated subject sees exactly these onsets, and none before its time.
  std::vector<acq::ShownTarget> seen;
  p.targets_shown_until(onsets[3].time_ns - 1, seen);
  EXPECT_EQ(seen.size(), 3u);
  p.targets_shown_until(clock.now(), seen);
  EXPECT_EQ(seen.size(), schedule.size());
}

TEST(WindowPresenter, EscapeAsksToEndTheSession) {
  auto rig = make_rig({{0.5, 0.5}});
  rig->presenter->update(rig->clock.now());
  EXPECT_FALSE(rig->presenter->quit_requested());
  rig->presenter->window().inject({InputEvent::Kind::Key, Key::Escape, true});
  rig->presenter->update(rig->clock.now());
  EXPECT_TRUE(rig->presenter->quit_requested());
}

TEST(WindowPresenter, SpacePausesTheScheduleAndResumesWhereItStopped) {
  auto rig = make_rig({{0.2, 0.2}, {0.7, 0.7}, {0.4, 0.6}});
  WindowPresenter& p = *rig->presenter;
  p.update(rig->clock.now());
  ASSERT_EQ(p.take_onsets().size(), 1u);
  rig->clock.advance_by(50'000'000);
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  p.update(rig->clock.now());  // pauses at 0.05 s of schedule time
  EXPECT_TRUE(p.paused());
  rig->clock.advance_by(2'000'000'000);
  p.update(rig->clock.now());
  EXPECT_TRUE(p.take_onsets().empty()) << "a paused schedule shows nothing new";
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  p.update(rig->clock.now());  // resumes; 0.05 s of schedule time left before target 1
  EXPECT_FALSE(p.paused());
  EXPECT_TRUE(p.take_onsets().empty());
  rig->clock.advance_by(49'000'000);
  p.update(rig->clock.now());
  EXPECT_TRUE(p.take_onsets().empty());
  rig->clock.advance_by(1'000'000);
  p.update(rig->clock.now());
  const auto onsets = p.take_onsets();
  ASSERT_EQ(onsets.size(), 1u);
  EXPECT_EQ(onsets[0].index, 1);
  EXPECT_NEAR(p.session_facts()["Paused_s"].get<double>(), 2.0, 1e-9);
}

TEST(WindowPresenter, ManualModeClickAndDragMoveTheTarget) {
  WindowPresenterOptions o;
  o.manual = true;
  auto rig = make_rig({}, o);
  WindowPresenter& p = *rig->presenter;
  const calibration::DisplayGeometry& d = p.display();
  p.update(rig->clock.now());
  auto onsets = p.take_onsets();
  ASSERT_EQ(onsets.size(), 1u) << "manual mode starts with the target at the centre";
  EXPECT_NEAR(onsets[0].x_m, d.width_m / 2, 1e-12);

  p.window().inject({InputEvent::Kind::MouseButton, Key::Other, true, 100.0, 80.0});
  p.update(rig->clock.now());
  onsets = p.take_onsets();
  ASSERT_EQ(onsets.size(), 1u);
  EXPECT_EQ(onsets[0].index, 1);
  EXPECT_NEAR(onsets[0].px_x, 100.0, 1e-9);
  EXPECT_NEAR(onsets[0].px_y, 80.0, 1e-9);
  auto blob = find_colour(p.last_frame(), kRed);
  ASSERT_TRUE(blob);
  EXPECT_NEAR(blob->centre_px[0], 100.0, 1.0);
  EXPECT_NEAR(blob->centre_px[1], 80.0, 1.0);

  // A drag: every cursor move while the button is down, the last one of a frame wins.
  p.window().inject({InputEvent::Kind::CursorMove, Key::Other, true, 200.0, 150.0});
  p.window().inject({InputEvent::Kind::CursorMove, Key::Other, true, 300.0, 200.0});
  p.update(rig->clock.now());
  onsets = p.take_onsets();
  ASSERT_EQ(onsets.size(), 1u);
  EXPECT_NEAR(onsets[0].px_x, 300.0, 1e-9);
  blob = find_colour(p.last_frame(), kRed);
  ASSERT_TRUE(blob);
  EXPECT_NEAR(blob->centre_px[0], 300.0, 1.0);
  EXPECT_NEAR(blob->centre_px[1], 200.0, 1.0);

  // Released: moving the mouse no longer moves the target.
  p.window().inject({InputEvent::Kind::MouseButton, Key::Other, false, 300.0, 200.0});
  p.window().inject({InputEvent::Kind::CursorMove, Key::Other, true, 400.0, 100.0});
  p.update(rig->clock.now());
  EXPECT_TRUE(p.take_onsets().empty());
}

TEST(WindowPresenter, PhotodiodePatchFlipsWithEveryTargetChange) {
  WindowPresenterOptions o;
  o.photodiode = true;
  auto rig = make_rig({{0.5, 0.5}, {0.6, 0.4}, {0.3, 0.3}}, o);
  WindowPresenter& p = *rig->presenter;
  std::vector<int> corner;
  for (int k = 0; k < 6; ++k) {  // two frames per target
    p.update(rig->clock.now());
    corner.push_back(p.last_frame().at(1, 1)[0]);
    rig->clock.advance_by(50'000'000);
  }
  EXPECT_EQ(corner, (std::vector<int>{255, 255, 0, 0, 255, 255}));
}

TEST(WindowPresenter, FeedbackCursorIsDrawnAtTheFingertip) {
  WindowPresenterOptions o;
  o.feedback_cursor = true;
  auto rig = make_rig({{0.2, 0.2}}, o);
  WindowPresenter& p = *rig->presenter;
  const calibration::DisplayGeometry& d = p.display();
  p.show_feedback(std::array<double, 2>{0.7 * d.width_m, 0.6 * d.height_m});
  p.update(rig->clock.now());
  const auto blob = find_colour(p.last_frame(), {255, 200, 0});
  ASSERT_TRUE(blob);
  const auto expected = d.px_from_m(0.7 * d.width_m, 0.6 * d.height_m);
  EXPECT_NEAR(blob->centre_px[0], expected[0], 1.0);
  EXPECT_NEAR(blob->centre_px[1], expected[1], 1.0);
}

TEST(WindowPresenter, IntroWaitsForSpaceThenCountsDown) {
  auto window = open_test_window();
  const calibration::DisplayGeometry d = window_display(*window, std::nullopt, "");
  acq::ManualClock clock;
  WindowPresenterOptions o;
  o.countdown_s = 1.0;
  WindowPresenter p(std::move(window), d, {}, o, clock);
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  EXPECT_TRUE(p.run_intro());
  EXPECT_GE(clock.now(), acq::ns_from_seconds(1.0));
  EXPECT_LT(clock.now(), acq::ns_from_seconds(1.1));
}

TEST(WindowPresenter, EscapeDuringTheIntroEndsTheSession) {
  auto window = open_test_window();
  const calibration::DisplayGeometry d = window_display(*window, std::nullopt, "");
  acq::ManualClock clock;
  WindowPresenter p(std::move(window), d, {}, {}, clock);
  p.window().inject({InputEvent::Kind::Key, Key::Escape, true});
  EXPECT_FALSE(p.run_intro());
  EXPECT_TRUE(p.quit_requested());
}

TEST(WindowPresenter, SessionFactsCountFramesAndDrops) {
  auto rig = make_rig({{0.5, 0.5}});
  WindowPresenter& p = *rig->presenter;
  for (int k = 0; k < 10; ++k) {
    p.update(rig->clock.now());
    rig->clock.advance_by(k == 5 ? 3 * kFrameNs : kFrameNs);  // one interval of 3 frames
  }
  const auto facts = p.session_facts();
  EXPECT_EQ(facts["StimulusFrames"], 10);
  EXPECT_EQ(facts["StimulusDroppedFrames"], 2);
  EXPECT_NEAR(facts["StimulusRefreshRate_Hz"].get<double>(), 60.0, 1e-3);
  EXPECT_EQ(facts["FlipTimestamps"], "after swap and glFinish");
}

}  // namespace
}  // namespace chaserig::stimulus
