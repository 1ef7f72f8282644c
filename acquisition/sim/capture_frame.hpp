// Where the simulated tracker sits: the pose of its capture frame in the screen frame, so the
// simulator can report positions as an uncalibrated tracker would (for calibration tests).
#pragma once

#include <array>

#include "fitting/core/vec3.hpp"

namespace chaserig::acquisition {

class CaptureFrame {
 public:
  CaptureFrame() = default;  // the screen frame itself
  // Origin in the screen frame (metres) and orientation as rotations about the screen's x, y, z
  // axes (radians), applied in that order: R = Rz Ry Rx.
  CaptureFrame(const Vec3& origin_m, double rx_rad, double ry_rad, double rz_rad);

  // A screen-frame point in capture coordinates: R^T (p - origin).
  Vec3 from_screen(const Vec3& p_screen) const;

 private:
  Vec3 origin_m_{0, 0, 0};
  std::array<Vec3, 3> rows_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // R^T
};

}  // namespace chaserig::acquisition
