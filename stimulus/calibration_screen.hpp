// What calibration shows on the stimulus window: the tag pattern pixel for pixel, or one point
// target at a time for point-touch calibration, each stamped at the flip that showed it.
#pragma once

#include "acquisition/clock.hpp"
#include "stimulus/colour.hpp"
#include "stimulus/gl_window.hpp"
#include "stimulus/tag_pattern.hpp"

namespace chaserig::stimulus {

struct PointTargetStyle {
  double diameter_mm = 10.0;
  Rgb colour{255, 255, 255};
  Rgb background{0, 0, 0};
};

class CalibrationScreen {
 public:
  // The window must show `display` pixel for pixel (see window_display()).
  CalibrationScreen(GlWindow& window, calibration::DisplayGeometry display,
                    acquisition::Clock& clock, PointTargetStyle style = {});

  // Throws std::invalid_argument when the pattern was laid out for another display.
  FlipStamp show_pattern(const TagPattern& pattern);
  // A disc with a one-pixel cross at its centre, so the fingertip has an exact point to touch.
  FlipStamp show_point(double x_m, double y_m);
  std::vector<InputEvent> poll_events() { return window_.poll_events(); }
  // The back buffer of the last frame shown, read just before its flip (for tests).
  void capture_frames(bool on) { capture_ = on; }
  const RgbImage& last_frame() const { return last_frame_; }

 private:
  FlipStamp present();
  GlWindow& window_;
  calibration::DisplayGeometry display_;
  acquisition::Clock& clock_;
  PointTargetStyle style_;
  bool capture_ = false;
  RgbImage last_frame_;
};

}  // namespace chaserig::stimulus
