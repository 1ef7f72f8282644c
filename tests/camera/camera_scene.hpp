// Test helper: what a known camera (intrinsics, distortion, pose before the screen) sees of a
// fingertip marker on a plane parallel to the screen, supersampled, blurred and noisy, written as
// a video, so the camera source is tested on real pixels through OpenCV's own video path.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "calibration/camera_model.hpp"
#include "tests/calibration/synthetic_camera.hpp"

namespace chaserig::camera_test {

struct Disc {
  std::array<double, 2> centre_m;  // screen frame x, y
  double diameter_m = 0.010;
  cv::Scalar bgr{235, 235, 235};
  std::optional<double> z_m =
      std::nullopt;  // the disc's height (parallel to the screen); unset: the plane's
};

struct SceneOptions {
  calibration::CameraModel camera;
  Eigen::Matrix4d T_screen_from_camera = Eigen::Matrix4d::Identity();
  double plane_m = 0.02;
  int supersample = 3;
  double blur_sigma_px = 0.7;
  double noise_sigma = 2.0;  // grey levels
  cv::Scalar background{30, 30, 30};
  std::vector<Disc> fixed;  // distractors that stay where they are
  unsigned seed = 1;
};

// A 640x480 camera with barrel distortion, 0.6 m before the screen, looking at it (tilted a
// little), and the matching models.
SceneOptions default_scene();
// The same camera at screen x = `x_m`, turned `turn_deg` about the screen's y axis, with its own
// k1: one of a stereo pair (0.15 m and 0.35 m, turned in 8 degrees, in the tests).
SceneOptions camera_at(double x_m, double turn_deg, double k1);

class SceneRenderer {
 public:
  explicit SceneRenderer(SceneOptions options);
  // One frame with the marker at `marker` (none: occluded), 8-bit BGR.
  cv::Mat render(const std::optional<Disc>& marker);
  const SceneOptions& options() const { return options_; }

 private:
  void draw(cv::Mat& image, const Disc& disc) const;

  SceneOptions options_;
  calibration::synthetic::RayGrid rays_;  // each supersampled pixel's undistorted ray
  cv::Mat base_;                          // CV_32FC3: the background with the fixed discs
  cv::RNG rng_;
};

// Writes `frames` as an MJPEG AVI at `fps` (what most webcams deliver); throws on failure.
void write_video(const std::filesystem::path& path, const std::vector<cv::Mat>& frames, double fps);

}  // namespace chaserig::camera_test
