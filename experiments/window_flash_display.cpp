// Draws the latency test's dark or bright patch and returns the flip's stamp (GLX_OML_sync_control
// or the rig clock after swap and glFinish, as GlWindow gives it).
#include "experiments/window_flash_display.hpp"

#include <algorithm>

#include "experiments/exit_codes.hpp"
#include "stimulus/gl_draw.hpp"

namespace chaserig::experiments {

WindowFlashDisplay::WindowFlashDisplay(stimulus::GlWindow& window, acquisition::Clock& clock,
                                       double patch_px)
    : window_(window), clock_(clock) {
  const double w = window.width_px(), h = window.height_px();
  const double side = patch_px > 0 ? std::min({patch_px, w, h}) : 0.0;
  left_px_ = side > 0 ? 0.5 * (w - side) : 0.0;
  top_px_ = side > 0 ? 0.5 * (h - side) : 0.0;
  right_px_ = side > 0 ? left_px_ + side : w;
  bottom_px_ = side > 0 ? top_px_ + side : h;
}

TimeNs WindowFlashDisplay::show(bool bright) {
  for (const auto& e : window_.poll_events()) {
    if (e.kind == stimulus::InputEvent::Kind::Key && e.key == stimulus::Key::Escape) {
      throw CommandFailed("camera-latency: stopped with Esc; nothing written", kExitFailure);
    }
  }
  if (window_.close_requested()) {
    throw CommandFailed("camera-latency: the window was closed; nothing written", kExitFailure);
  }
  window_.make_current();
  stimulus::begin_frame(window_.width_px(), window_.height_px(), {0, 0, 0});
  if (bright) stimulus::fill_rect(left_px_, top_px_, right_px_, bottom_px_, {255, 255, 255});
  return window_.flip(clock_).time_ns;
}

}  // namespace chaserig::experiments
