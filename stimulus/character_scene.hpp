// The interactive character (the paper's Figure 7): a drawn arm, posed by the arm IK of the BVH
// export, whose fingertip is driven by the generative chasing model chasing the target the user
// moves with the mouse or a session's targets, or replays a recorded (e.g. reproduced) path.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "acquisition/clock.hpp"
#include "calibration/display_geometry.hpp"
#include "fitting/arm_ik.hpp"
#include "fitting/chasing_subject.hpp"
#include "stimulus/colour.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::stimulus {

using Point2m = std::array<double, 2>;

struct CharacterTarget {
  double onset_s = 0.0;  // from the scene's start
  Point2m position_m{};  // screen frame
};

// A hand path to replay: sample times from the scene's start, screen-frame positions.
struct CharacterPath {
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<bool> valid;
};

struct CharacterOptions {
  // Targets shown at their onsets instead of where the mouse is (empty: the mouse).
  std::vector<CharacterTarget> schedule;
  // The fingertip follows this path instead of the model (the schedule is still shown).
  std::optional<CharacterPath> path;
  fitting::ArmLengths arm;
  std::optional<Vec3> shoulder_m;  // default: fitting::default_shoulder for the display
  Vec3 pole{1.0, -1.0, 0.0};
  // Under the mouse, a new target once the pointer is this far from the last one shown, so a
  // moving pointer gives the model targets to chase without one per pixel.
  double mouse_step_m = 0.002;
};

class CharacterScene {
 public:
  // The window must show `display` pixel for pixel.
  CharacterScene(GlWindow& window, calibration::DisplayGeometry display,
                 const fitting::ModelParams& model, std::uint64_t seed, acquisition::Clock& clock,
                 CharacterOptions options = {});

  // One frame: input (the pointer moves the target, Esc ends), model or replay, draw, flip.
  // False once the user asked to end, or a replay has passed its last target and sample.
  bool step();
  Point2m hand_m() const { return hand_; }  // the fingertip, as drawn (x, y)
  Point2m target_m() const { return target_; }
  int targets_shown() const { return next_index_; }
  const fitting::ArmPose& pose() const { return pose_; }
  void capture_frames(bool on) { capture_ = on; }
  const RgbImage& last_frame() const { return last_frame_; }

  static constexpr Rgb kHandColour{255, 160, 40};
  static constexpr Rgb kTargetColour{255, 255, 255};

 private:
  void read_input();
  Vec3 fingertip_at(double t_s);
  void draw();

  GlWindow& window_;
  calibration::DisplayGeometry display_;
  acquisition::Clock& clock_;
  CharacterOptions options_;
  Vec3 shoulder_m_;
  fitting::ChasingSubject subject_;
  TimeNs t0_;
  Point2m target_{}, hand_{};
  std::optional<Point2m> moved_;  // where the user put the target this frame
  std::optional<Point2m> pointer_;
  bool quit_ = false;
  int next_index_ = 0;
  std::size_t path_index_ = 0;
  double end_s_ = 0.0;  // a replay's end
  fitting::ArmPose pose_;
  bool capture_ = false;
  RgbImage last_frame_;
};

}  // namespace chaserig::stimulus
