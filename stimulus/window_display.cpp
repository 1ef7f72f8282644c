// The window's geometry: a fullscreen window is the monitor; a windowed one has the monitor's
// pixel pitch, so a target of N mm is N mm on the glass either way.
#include "stimulus/window_display.hpp"

#include <stdexcept>

namespace chaserig::stimulus {

WindowOptions window_options_for(std::optional<int> monitor,
                                 const std::optional<calibration::DisplayGeometry>& file) {
  WindowOptions o;
  o.monitor = monitor;
  if (file) {
    o.width_px = file->width_px;
    o.height_px = file->height_px;
  }
  return o;
}

calibration::DisplayGeometry window_display(const GlWindow& w,
                                            const std::optional<calibration::DisplayGeometry>& file,
                                            const std::string& file_name) {
  if (file) {
    if (file->width_px != w.width_px() || file->height_px != w.height_px()) {
      throw std::runtime_error(file_name + ": the display file says " +
                               std::to_string(file->width_px) + " x " +
                               std::to_string(file->height_px) + " px but the stimulus window " +
                               "has " + std::to_string(w.width_px()) + " x " +
                               std::to_string(w.height_px()) + " px (fields width_px, height_px)");
    }
    return *file;
  }
  if (w.monitor_width_mm() <= 0 || w.monitor_height_mm() <= 0) {
    throw std::runtime_error(
        "the monitor does not report its physical size; give --display FILE with width_m and "
        "height_m measured on the glass");
  }
  calibration::DisplayGeometry d;
  d.width_px = w.width_px();
  d.height_px = w.height_px();
  d.width_m = w.monitor_width_mm() * 1e-3 * w.width_px() / w.monitor_width_px();
  d.height_m = w.monitor_height_mm() * 1e-3 * w.height_px() / w.monitor_height_px();
  return d;
}

DisplaySize window_display_size(const GlWindow& w,
                                const std::optional<calibration::DisplayGeometry>& file,
                                const std::string& file_name) {
  if (file) return file_display_size(file_name);
  DisplaySize s = monitor_display_size(w.monitor_width_px(), w.monitor_height_px(),
                                       w.monitor_width_mm(), w.monitor_height_mm());
  if (!w.fullscreen()) s.source += ", scaled to the window's pixels";
  return s;
}

}  // namespace chaserig::stimulus
