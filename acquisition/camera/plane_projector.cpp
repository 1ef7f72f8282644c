// Ray-plane intersection through the camera's distortion model.
#include "acquisition/camera/plane_projector.hpp"

#include <cmath>

namespace chaserig::acquisition::camera {

PlaneProjector::PlaneProjector(calibration::CameraModel camera,
                               const FrameMapping& screen_from_camera, double plane_m)
    : camera_(std::move(camera)), screen_from_camera_(screen_from_camera), plane_m_(plane_m) {}

std::optional<std::array<double, 3>> PlaneProjector::camera_point(cv::Point2d px) const {
  const auto n = calibration::undistort_normalized(camera_, {px});
  const std::array<double, 3> d{n[0].x, n[0].y, 1.0};
  const auto& m = screen_from_camera_.m;
  // screen z of the point s*d is s * (M d)_z + t_z; solve it for the plane.
  const double dz = m[2][0] * d[0] + m[2][1] * d[1] + m[2][2] * d[2];
  if (std::abs(dz) < 1e-12) return std::nullopt;
  const double s = (plane_m_ - m[2][3]) / dz;
  if (!(s > 0.0)) return std::nullopt;
  return std::array<double, 3>{s * d[0], s * d[1], s * d[2]};
}

double PlaneProjector::pixels_for(double size_m) const {
  // Along the optical axis (the pixel at the principal point) to the plane.
  const auto centre = camera_point({camera_.K(0, 2), camera_.K(1, 2)});
  const double depth = centre ? (*centre)[2] : 0.6;
  return size_m * camera_.K(0, 0) / depth;
}

}  // namespace chaserig::acquisition::camera
