// Board views and the screen pattern rendered by ray casting (tests/calibration's synthetic
// camera), detected and fitted by the calibration library as the calibrate commands do.
#include "user_calibration.hpp"

#include <Eigen/Dense>

#include "calibration/calibration_file.hpp"
#include "calibration/camera_intrinsics.hpp"
#include "calibration/screen_pose.hpp"
#include "calibration/tag_detector.hpp"
#include "tests/calibration/synthetic_camera.hpp"

namespace chaserig::camera_test {
namespace fs = std::filesystem;
namespace syn = calibration::synthetic;

UserCalibration calibrate_from_views(const fs::path& dir, const SceneOptions& scene,
                                     unsigned seed) {
  fs::create_directories(dir);
  const calibration::TagFamily family("tag36h11");
  calibration::DetectorOptions full_resolution;
  full_resolution.decimate = 1.0;
  const calibration::TagDetector detector(full_resolution);
  const syn::RayGrid grid(scene.camera, 2);
  syn::RenderOptions render;
  render.seed = seed;

  // A board printed at 150 dpi on a 0.2 m x 0.15 m sheet, ids from 300 as `chaserig board`'s.
  const calibration::DisplayGeometry sheet{1181, 886, 0.2, 0.15};
  calibration::GridSpec spec = calibration::fill_grid(sheet, family, 5, 7, 40);
  spec.first_id = 300;
  const calibration::PatternLayout board = calibration::layout_grid(sheet, family, spec);
  const cv::Mat board_texture = calibration::render_layout(board);
  const Eigen::Vector3d centre(0.1, 0.075, 0.0);
  std::vector<std::vector<calibration::TagDetection>> views;
  for (int v = 0; v < 10; ++v) {
    // Around the board and tilted, the board in every part of the image in turn.
    const double a = v * 2 * M_PI / 10;
    const Eigen::Vector3d eye =
        centre + Eigen::Vector3d(0.12 * std::cos(a), 0.09 * std::sin(a), 0.3 + 0.015 * v);
    const Eigen::Vector3d look =
        centre + Eigen::Vector3d(-0.06 * std::cos(a), -0.045 * std::sin(a), 0);
    render.seed = seed * 100 + static_cast<unsigned>(v);
    views.push_back(detector.detect(
        syn::render_view(grid, board, board_texture, syn::look_at(eye, look).inverse(), render)));
  }
  const auto intrinsics = calibration::calibrate_intrinsics(
      board, views, cv::Size(scene.camera.width, scene.camera.height));

  // The screen's pattern, seen from where the camera will watch the fingertip.
  const calibration::DisplayGeometry display{1000, 600, 0.5, 0.3};
  const calibration::PatternLayout pattern =
      calibration::layout_grid(display, family, calibration::fill_grid(display, family, 5, 8, 40));
  render.seed = seed * 100 + 99;
  const cv::Mat screen = syn::render_view(grid, pattern, calibration::render_layout(pattern),
                                          scene.T_screen_from_camera.inverse(), render);
  const auto pose =
      calibration::estimate_screen_pose(intrinsics.camera, pattern, {detector.detect(screen)});

  UserCalibration out;
  out.model = intrinsics.camera;
  out.T_screen_from_camera = pose.T_screen_from_camera;
  out.screen_rms_mm = pose.rms_mm;
  out.camera = dir / "user_camera.json";
  calibration::write_camera(out.camera.string(), out.model);
  calibration::CalibrationFile file;
  file.kind = "screen";
  file.T_screen_from_capture = pose.T_screen_from_camera;
  file.rms_mm = pose.rms_mm;
  file.residuals_mm = pose.residuals_mm;
  file.created = calibration::utc_now_iso8601();
  file.device = "rendered views";
  out.calibration = dir / "user_calib.json";
  calibration::write_calibration(out.calibration.string(), file);
  return out;
}

}  // namespace chaserig::camera_test
