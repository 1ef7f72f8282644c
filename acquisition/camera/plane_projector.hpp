// One camera's pixels to 3-D: the viewing ray of an (undistorted) pixel meets a plane parallel
// to the screen at a known height, which is where a fingertip held plane_mm before it moves.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "acquisition/frame_mapping.hpp"
#include "calibration/camera_model.hpp"

namespace chaserig::acquisition::camera {

class PlaneProjector {
 public:
  // `screen_from_camera`: the run's calibration (calibrate screen, the same camera); the plane
  // is z = plane_m in the screen frame.
  PlaneProjector(calibration::CameraModel camera, const FrameMapping& screen_from_camera,
                 double plane_m);
  // The pixel's point on the plane in the camera frame (metres), so the run's calibration maps
  // it to the screen as it does any device's; nullopt when the ray misses the plane (behind).
  std::optional<std::array<double, 3>> camera_point(cv::Point2d px) const;
  // The marker's expected diameter in pixels at the plane's distance from the camera.
  double pixels_for(double size_m) const;
  const calibration::CameraModel& camera() const { return camera_; }

 private:
  calibration::CameraModel camera_;
  FrameMapping screen_from_camera_;
  double plane_m_;
};

}  // namespace chaserig::acquisition::camera
