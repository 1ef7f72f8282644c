// A fixed map from a device's capture frame into the screen frame (a calibration's transform):
// positions through the affine 3x4, orientations through its rotation.
#pragma once

#include <array>

namespace chaserig::acquisition {

struct FrameMapping {
  // p_screen = m[:, 0:3] * p + m[:, 3]; the 3x3 block is a rotation times a positive scale.
  std::array<std::array<double, 4>, 3> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

  std::array<double, 3> point(const std::array<double, 3>& p) const;
  // A unit quaternion (w, x, y, z) of the capture frame rotated into the screen frame.
  std::array<double, 4> orientation(const std::array<double, 4>& q) const;
};

}  // namespace chaserig::acquisition
