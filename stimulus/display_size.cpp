// The limits: the finest monitor pitch in use is ~0.08 mm (a 13-inch 4K laptop), the coarsest
// ~1 mm (an 85-inch 1080p panel); EDID sizes are whole millimetres or centimetres, so pixels
// more than 5 % from square are a wrong report, not a panel.
#include "stimulus/display_size.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace chaserig::stimulus {

namespace {

constexpr double kMinPitch_mm = 0.07, kMaxPitch_mm = 1.5;
constexpr double kSquareTolerance = 0.05;
constexpr double kXDefaultDpi = 96.0;

std::string format(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char text[200];
  std::snprintf(text, sizeof text, f, a, b, c, d);
  return text;
}

}  // namespace

nlohmann::json DisplaySize::to_json() const { return {{"Source", source}, {"Warnings", warnings}}; }

DisplaySize file_display_size(const std::string& file_name) {
  return {"the display file " + file_name, {}};
}

DisplaySize default_display_size() {
  return {"the default: the paper's 40-inch 1920 x 1080 px panel (no --display file)", {}};
}

DisplaySize monitor_display_size(int width_px, int height_px, int width_mm, int height_mm) {
  DisplaySize s;
  s.source = "the monitor's own report (EDID through the X server, " + std::to_string(width_mm) +
             " x " + std::to_string(height_mm) + " mm for " + std::to_string(width_px) + " x " +
             std::to_string(height_px) + " px; no --display file)";
  const double pitch_x = static_cast<double>(width_mm) / width_px;
  const double pitch_y = static_cast<double>(height_mm) / height_px;
  const char* hint = "; measure the glass and give --display FILE";
  if (std::abs(width_mm - width_px * 25.4 / kXDefaultDpi) < 1.0 &&
      std::abs(height_mm - height_px * 25.4 / kXDefaultDpi) < 1.0) {
    s.warnings.push_back(
        "the monitor's size is exactly 96 dpi, what an X server reports when it does not know "
        "the size (Xvfb, VNC, a monitor without EDID): it is not a measurement" +
        std::string(hint));
  }
  for (const double pitch : {pitch_x, pitch_y}) {
    if (pitch < kMinPitch_mm || pitch > kMaxPitch_mm) {
      s.warnings.push_back(format("a pixel pitch of %.3f mm is outside what monitors have "
                                  "(%.2f-%.1f mm)",
                                  pitch, kMinPitch_mm, kMaxPitch_mm) +
                           hint);
      break;
    }
  }
  if (std::abs(pitch_x / pitch_y - 1.0) > kSquareTolerance) {
    s.warnings.push_back(format("the reported size's aspect ratio %.3f does not match the "
                                "pixels' %.3f (pixels %.3f x %.3f mm would not be square)",
                                static_cast<double>(width_mm) / height_mm,
                                static_cast<double>(width_px) / height_px, pitch_x, pitch_y) +
                         hint);
  }
  return s;
}

void print_display_size(const calibration::DisplayGeometry& d, const DisplaySize& size,
                        std::ostream& out) {
  out << "display   " << format("%.3f x %.3f m, ", d.width_m, d.height_m) << d.width_px << " x "
      << d.height_px << format(" px (%.3f mm/px), from ", d.width_m / d.width_px * 1e3)
      << size.source << "\n";
  for (const std::string& w : size.warnings) out << "warning   display size: " << w << "\n";
}

}  // namespace chaserig::stimulus
