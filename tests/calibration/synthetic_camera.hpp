// Test helper: renders what a known camera (intrinsics, distortion, pose) sees of a flat tag
// pattern, with supersampling, blur and noise, so detection and calibration run on real pixels.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calibration/camera_model.hpp"
#include "calibration/pattern_layout.hpp"

namespace chaserig::calibration::synthetic {

struct RenderOptions {
  int supersample = 2;
  double blur_sigma_px = 0.6;
  double noise_sigma = 2.0;  // grey levels
  double background = 90.0;  // what lies outside the pattern
  unsigned seed = 1;
};

// The undistorted normalised ray of every supersampled pixel of a camera; computed once per
// camera because inverting the distortion is the slow part.
class RayGrid {
 public:
  RayGrid(const CameraModel& camera, int supersample);
  const CameraModel& camera() const { return camera_; }
  int supersample() const { return supersample_; }
  const cv::Mat& rays() const { return rays_; }  // CV_64FC2, (H*s) x (W*s)

 private:
  CameraModel camera_;
  int supersample_;
  cv::Mat rays_;
};

// T_camera_from_pattern maps pattern-frame metres (layout corners_m, z = 0) to the camera frame.
cv::Mat render_view(const RayGrid& grid, const PatternLayout& layout, const cv::Mat& texture,
                    const Eigen::Matrix4d& T_camera_from_pattern, const RenderOptions& options);

// A camera at `position_m` (pattern frame) looking at `target_m`, image v pointing along -y of
// the pattern (so the pattern appears upright): returns T_pattern_from_camera.
Eigen::Matrix4d look_at(const Eigen::Vector3d& position_m, const Eigen::Vector3d& target_m);

}  // namespace chaserig::calibration::synthetic
