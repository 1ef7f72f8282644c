// The latency test's display: a black stimulus window whose patch (a centred square or the whole
// screen) flips to white, stamped as the presenter stamps its flips.
#pragma once

#include "acquisition/clock.hpp"
#include "experiments/camera_latency.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::experiments {

class WindowFlashDisplay final : public FlashDisplay {
 public:
  // `patch_px` is the square's side; 0 or more than the window flashes the whole window.
  WindowFlashDisplay(stimulus::GlWindow& window, acquisition::Clock& clock, double patch_px);
  // Throws CommandFailed (exit 1) when Esc is pressed or the window is closed.
  TimeNs show(bool bright) override;

 private:
  stimulus::GlWindow& window_;
  acquisition::Clock& clock_;
  double left_px_, top_px_, right_px_, bottom_px_;
};

}  // namespace chaserig::experiments
