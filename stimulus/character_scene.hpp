// The interactive character (the paper's Figure 7): a drawn two-link arm whose hand is driven by
// the generative chasing model, chasing the target the user moves with the mouse, in real time.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "acquisition/clock.hpp"
#include "calibration/display_geometry.hpp"
#include "fitting/chasing_subject.hpp"
#include "stimulus/colour.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::stimulus {

using Point2m = std::array<double, 2>;

// Shoulder, elbow and hand of a planar two-link arm reaching for `hand_m` (clamped to its reach),
// elbow on the right of the shoulder-hand line.
struct ArmPose {
  Point2m shoulder, elbow, hand;
};
ArmPose arm_pose(Point2m shoulder_m, double upper_m, double fore_m, Point2m hand_m);

class CharacterScene {
 public:
  // The window must show `display` pixel for pixel. The arm's shoulder sits at the bottom centre
  // and its links reach every corner.
  CharacterScene(GlWindow& window, calibration::DisplayGeometry display,
                 const fitting::ModelParams& model, std::uint64_t seed, acquisition::Clock& clock);

  // One frame: input (click/drag moves the target, Esc ends), model, draw, flip. False once the
  // user asked to end.
  bool step();
  Point2m hand_m() const { return hand_; }
  Point2m target_m() const { return target_; }
  int targets_shown() const { return next_index_; }
  void capture_frames(bool on) { capture_ = on; }
  const RgbImage& last_frame() const { return last_frame_; }

  static constexpr Rgb kHandColour{255, 160, 40};
  static constexpr Rgb kTargetColour{255, 255, 255};

 private:
  GlWindow& window_;
  calibration::DisplayGeometry display_;
  acquisition::Clock& clock_;
  fitting::ChasingSubject subject_;
  TimeNs t0_;
  Point2m target_{}, hand_{};
  std::optional<Point2m> moved_;  // where the user put the target this frame
  bool dragging_ = false, quit_ = false;
  int next_index_ = 0;
  bool capture_ = false;
  RgbImage last_frame_;
};

}  // namespace chaserig::stimulus
