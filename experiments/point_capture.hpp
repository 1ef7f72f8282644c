// Live point capture for `chaserig calibrate points --device`: each target is shown, the rig waits
// until the fingertip has moved to it and held still, and keeps that still window's mean.
#pragma once

#include <array>
#include <iosfwd>
#include <vector>

#include "acquisition/pipeline/pipeline.hpp"
#include "calibration/point_registration.hpp"
#include "calibration/still_window.hpp"
#include "experiments/point_screens.hpp"

namespace chaserig::experiments {

struct PointCaptureOptions {
  calibration::StillWindowOptions still;  // how long and how still the fingertip must be held
  // The fingertip must first travel this far from where it was when the target appeared, so a
  // hand still resting on the previous target is not taken for this one (capture units, metres).
  double min_move_mm = 20.0;
  double timeout_s = 30.0;  // a target not captured by then is skipped
};

struct PointCapture {
  std::vector<calibration::PointPair> pairs;  // captured targets, in the order shown
  std::vector<int> captured;                  // their target indices
  std::vector<int> skipped;                   // timed out, or skipped by the operator
  bool cancelled = false;                     // Esc or the window closed
  acquisition::DeviceFaults faults;
};

// Shows targets[i] (screen frame, metres, on the screen plane z = 0) one after another and
// captures each from the pipeline, which must be started; progress lines go to `progress`. Ctrl-C
// cancels. Throws CommandFailed (device exit code) when the device fails or its stream ends.
PointCapture capture_points(acquisition::Pipeline& pipeline, acquisition::Clock& clock,
                            PointScreen& screen, const std::vector<std::array<double, 2>>& targets,
                            const PointCaptureOptions& options, std::ostream& progress);

}  // namespace chaserig::experiments
