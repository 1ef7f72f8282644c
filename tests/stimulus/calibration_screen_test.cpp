// Calibration frames on the window: the pattern appears pixel for pixel as `chaserig pattern`
// writes it, and a point target is centred where asked.
#include "stimulus/calibration_screen.hpp"

#include <gtest/gtest.h>

#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

TEST(CalibrationScreen, ShowsThePatternImagePixelForPixel) {
  auto w = testing::open_test_window(800, 450);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CalibrationScreen screen(*w, d, clock);
  screen.capture_frames(true);
  const TagPattern pattern = make_tag_grid(d, {});
  screen.show_pattern(pattern);
  const RgbImage& shown = screen.last_frame();
  ASSERT_EQ(shown.width, pattern.image.width);
  std::size_t different = 0;
  for (int v = 0; v < shown.height; ++v) {
    for (int u = 0; u < shown.width; ++u) {
      different += shown.at(u, v)[0] != pattern.image.at(u, v) ? 1 : 0;
    }
  }
  EXPECT_EQ(different, 0u);
}

TEST(CalibrationScreen, PointTargetIsCentredWhereAsked) {
  auto w = testing::open_test_window(640, 360);
  const calibration::DisplayGeometry d = window_display(*w, std::nullopt, "");
  acquisition::ManualClock clock;
  CalibrationScreen screen(*w, d, clock, {12.0, {0, 255, 0}, {0, 0, 0}});
  screen.capture_frames(true);
  for (const auto& f : {std::array<double, 2>{0.25, 0.25}, {0.8, 0.7}, {0.5, 0.5}}) {
    const FlipStamp flip = screen.show_point(f[0] * d.width_m, f[1] * d.height_m);
    EXPECT_EQ(flip.time_ns, clock.now());
    const auto blob = testing::find_colour(screen.last_frame(), {0, 255, 0});
    ASSERT_TRUE(blob);
    const auto expected = d.px_from_m(f[0] * d.width_m, f[1] * d.height_m);
    EXPECT_NEAR(blob->centre_px[0], expected[0], 1.0);
    EXPECT_NEAR(blob->centre_px[1], expected[1], 1.0);
  }
}

}  // namespace
}  // namespace chaserig::stimulus
