// Test helper: the calibration a user would make of a rendered camera, from its own pixels:
// CAMERA_JSON from views of a printed AprilTag board (calibrate_intrinsics, k3 held) and CALIB_JSON
// from the on-screen pattern seen from where the camera stands (estimate_screen_pose), so the
// camera tests measure the whole chain, not the tracker alone with a perfect model.
#pragma once

#include <filesystem>

#include "camera_scene.hpp"

namespace chaserig::camera_test {

struct UserCalibration {
  std::filesystem::path camera;       // CAMERA_JSON
  std::filesystem::path calibration;  // CALIB_JSON (kind "screen")
  calibration::CameraModel model;
  Eigen::Matrix4d T_screen_from_camera;
  double screen_rms_mm = 0.0;
};

// 10 views of a 5x7 board of 20 mm tags from 0.3-0.45 m and the pattern on the 0.5 m x 0.3 m
// display (as render_session's), rendered with blur and noise seeded by `seed`; files into `dir`.
UserCalibration calibrate_from_views(const std::filesystem::path& dir, const SceneOptions& scene,
                                     unsigned seed);

}  // namespace chaserig::camera_test
