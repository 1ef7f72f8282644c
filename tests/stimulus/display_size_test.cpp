// Where the display size came from and the checks on a monitor's own report: Xvfb's 96 dpi
// fake, pitches no monitor has, pixels that would not be square; a real panel passes.
#include "stimulus/display_size.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace chaserig::stimulus {
namespace {

bool mentions(const DisplaySize& s, const std::string& what) {
  for (const auto& w : s.warnings) {
    if (w.find(what) != std::string::npos) return true;
  }
  return false;
}

TEST(DisplaySize, XvfbsFakeMonitorIsFlaggedAsTheXDefault) {
  // What Xvfb -screen 0 1920x1080x24 reports, and its 1280x1024 default screen.
  for (const auto& [w, h, wmm, hmm] :
       {std::array<int, 4>{1920, 1080, 508, 285}, std::array<int, 4>{1280, 1024, 338, 270}}) {
    const DisplaySize s = monitor_display_size(w, h, wmm, hmm);
    ASSERT_EQ(s.warnings.size(), 1u) << w;
    EXPECT_TRUE(mentions(s, "96 dpi")) << s.warnings[0];
    EXPECT_TRUE(mentions(s, "--display FILE"));
    EXPECT_NE(s.source.find(std::to_string(wmm) + " x " + std::to_string(hmm) + " mm"),
              std::string::npos)
        << s.source;
  }
}

TEST(DisplaySize, RealPanelsPass) {
  // A 24-inch 1080p monitor, the paper's 40-inch panel, a 13-inch 4K laptop, an 85-inch TV.
  for (const auto& [w, h, wmm, hmm] :
       {std::array<int, 4>{1920, 1080, 531, 299}, std::array<int, 4>{1920, 1080, 886, 498},
        std::array<int, 4>{3840, 2160, 294, 165}, std::array<int, 4>{1920, 1080, 1872, 1053}}) {
    EXPECT_TRUE(monitor_display_size(w, h, wmm, hmm).warnings.empty()) << wmm << " mm";
  }
}

TEST(DisplaySize, PitchesNoMonitorHasAreFlagged) {
  // A 1080p monitor that says it is 4.5 inches across; a projector's 5 m guess.
  EXPECT_TRUE(mentions(monitor_display_size(1920, 1080, 100, 56), "pixel pitch of 0.052"));
  EXPECT_FALSE(mentions(monitor_display_size(1920, 1080, 100, 56), "aspect"));
  EXPECT_TRUE(mentions(monitor_display_size(1280, 800, 5000, 3125), "outside what monitors"));
}

TEST(DisplaySize, ASizeThatDoesNotMatchTheAspectRatioIsFlagged) {
  const DisplaySize s = monitor_display_size(1920, 1080, 531, 400);
  EXPECT_TRUE(mentions(s, "aspect ratio 1.327 does not match the pixels' 1.778")) << s.warnings[0];
}

TEST(DisplaySize, PrintedWithItsSourceAndOneLinePerWarning) {
  calibration::DisplayGeometry d;
  d.width_m = 0.508;
  d.height_m = 0.285;
  std::ostringstream out;
  print_display_size(d, monitor_display_size(1920, 1080, 508, 285), out);
  EXPECT_EQ(out.str().rfind("display   0.508 x 0.285 m, 1920 x 1080 px (0.265 mm/px), from the "
                            "monitor's own report",
                            0),
            0u)
      << out.str();
  EXPECT_NE(out.str().find("\nwarning   display size: the monitor's size is exactly 96 dpi"),
            std::string::npos)
      << out.str();
  const auto json = file_display_size("rig/display.json").to_json();
  EXPECT_EQ(json["Source"], "the display file rig/display.json");
  EXPECT_TRUE(json["Warnings"].empty());
}

}  // namespace
}  // namespace chaserig::stimulus
