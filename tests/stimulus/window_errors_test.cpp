// Bad input for the stimulus window: no display, a monitor that is not there, a display file
// that does not describe the window. Each must fail with a message that says what to do.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "stimulus/window_display.hpp"
#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type";
  return {};
}

TEST(WindowErrors, NoDisplaySuggestsTheHeadlessPresenter) {
  const std::string display = std::getenv("DISPLAY");
  unsetenv("DISPLAY");
  const std::string m = message_of<DisplayUnavailable>([] { testing::open_test_window(); });
  setenv("DISPLAY", display.c_str(), 1);
  EXPECT_NE(m.find("--presenter headless"), std::string::npos) << m;
  EXPECT_NE(m.find("DISPLAY is not set"), std::string::npos) << m;
  // The display is back: windows open again in the same process.
  EXPECT_NO_THROW(testing::open_test_window());
}

TEST(WindowErrors, MonitorIndexOutOfRangeNamesTheRange) {
  WindowOptions o;
  o.monitor = 3;
  const std::string m = message_of<std::invalid_argument>([&] { GlWindow w(o); });
  EXPECT_NE(m.find("--monitor 3"), std::string::npos) << m;
  EXPECT_NE(m.find("0..0"), std::string::npos) << m;
}

TEST(WindowErrors, WindowLargerThanTheMonitorIsRefused) {
  const std::string m =
      message_of<std::invalid_argument>([] { testing::open_test_window(4000, 3000); });
  EXPECT_NE(m.find("does not fit"), std::string::npos) << m;
}

TEST(WindowErrors, DisplayFileThatIsNotTheWindowNamesFileAndFields) {
  auto w = testing::open_test_window(640, 360);
  calibration::DisplayGeometry file;  // 1920 x 1080
  const std::string m =
      message_of<std::runtime_error>([&] { window_display(*w, file, "rig/display.json"); });
  EXPECT_NE(m.find("rig/display.json"), std::string::npos) << m;
  EXPECT_NE(m.find("width_px"), std::string::npos) << m;
}

TEST(WindowErrors, FullscreenOnAMonitorUsesItsModeAndPhysicalSize) {
  WindowOptions o;
  o.monitor = 0;
  o.vsync = false;
  GlWindow w(o);
  EXPECT_TRUE(w.fullscreen());
  EXPECT_EQ(w.width_px(), 1920);
  EXPECT_EQ(w.height_px(), 1080);
  const calibration::DisplayGeometry d = window_display(w, std::nullopt, "");
  EXPECT_NEAR(d.width_m, w.monitor_width_mm() * 1e-3, 1e-12);
  // A display file of the right size overrides the metres (EDID sizes are often rounded).
  calibration::DisplayGeometry file;
  file.width_m = 0.5;
  file.height_m = 0.3;
  EXPECT_EQ(window_display(w, file, "f").width_m, 0.5);
}

}  // namespace
}  // namespace chaserig::stimulus
