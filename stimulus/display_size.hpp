// Where a run's display size came from (a display file, the monitor's own report, the default)
// and what is doubtful about a monitor's report, for stderr and the session's sidecar.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/display_geometry.hpp"

namespace chaserig::stimulus {

struct DisplaySize {
  std::string source;
  std::vector<std::string> warnings;
  nlohmann::json to_json() const;  // {"Source", "Warnings": [...]}
};

DisplaySize file_display_size(const std::string& file_name);
DisplaySize default_display_size();  // the paper's 40-inch panel
// A monitor's physical size as it reports it (EDID through the X server), checked against what
// monitors are: a pixel pitch of 0.07-1.5 mm, square pixels, not the X server's 96 dpi default.
DisplaySize monitor_display_size(int width_px, int height_px, int width_mm, int height_mm);

// "display   0.508 x 0.285 m, 1920 x 1080 px (0.265 mm/px), from ..." and a line per warning.
void print_display_size(const calibration::DisplayGeometry& display, const DisplaySize& size,
                        std::ostream& out);

}  // namespace chaserig::stimulus
