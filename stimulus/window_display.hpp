// The display geometry of a stimulus window: its drawable pixels and, in metres, the monitor's
// physical size from GLFW (EDID) unless a display file overrides it.
#pragma once

#include <optional>
#include <string>

#include "calibration/display_geometry.hpp"
#include "stimulus/display_size.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::stimulus {

// The window options that show `file` (if any) pixel for pixel: a windowed window of the file's
// size, or fullscreen on `monitor`.
WindowOptions window_options_for(std::optional<int> monitor,
                                 const std::optional<calibration::DisplayGeometry>& file);

// Throws std::runtime_error naming `file_name` when the file's pixels are not the window's, and
// asking for a display file when the monitor reports no physical size.
calibration::DisplayGeometry window_display(const GlWindow& window,
                                            const std::optional<calibration::DisplayGeometry>& file,
                                            const std::string& file_name);

// Where window_display() took the size from: the file, or the monitor's report (checked).
DisplaySize window_display_size(const GlWindow& window,
                                const std::optional<calibration::DisplayGeometry>& file,
                                const std::string& file_name);

}  // namespace chaserig::stimulus
