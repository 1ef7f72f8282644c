// Calibration frames: the pattern image as a texture at 1:1, or a point target on the background.
#include "stimulus/calibration_screen.hpp"

#include <stdexcept>

#include "stimulus/gl_draw.hpp"

namespace chaserig::stimulus {

CalibrationScreen::CalibrationScreen(GlWindow& window, calibration::DisplayGeometry display,
                                     acquisition::Clock& clock, PointTargetStyle style)
    : window_(window), display_(display), clock_(clock), style_(style) {}

FlipStamp CalibrationScreen::present() {
  if (capture_) last_frame_ = window_.read_back_buffer();
  return window_.flip(clock_);
}

FlipStamp CalibrationScreen::show_pattern(const TagPattern& pattern) {
  if (pattern.image.width != display_.width_px || pattern.image.height != display_.height_px) {
    throw std::invalid_argument("calibration pattern is " + std::to_string(pattern.image.width) +
                                " x " + std::to_string(pattern.image.height) +
                                " px but the window shows " + std::to_string(display_.width_px) +
                                " x " + std::to_string(display_.height_px) + " px");
  }
  begin_frame(display_.width_px, display_.height_px, {255, 255, 255});
  draw_grey_image(pattern.image);
  return present();
}

FlipStamp CalibrationScreen::show_point(double x_m, double y_m) {
  begin_frame(display_.width_px, display_.height_px, style_.background);
  const auto px = display_.px_from_m(x_m, y_m);
  const double r = style_.diameter_mm * 1e-3 / 2 * display_.width_px / display_.width_m;
  fill_disc(px[0], px[1], r, style_.colour);
  fill_rect(px[0] - r, px[1] - 0.5, px[0] + r, px[1] + 0.5, style_.background);
  fill_rect(px[0] - 0.5, px[1] - r, px[0] + 0.5, px[1] + r, style_.background);
  return present();
}

}  // namespace chaserig::stimulus
