// Applying a capture-to-screen mapping to points and orientations.
#include "acquisition/frame_mapping.hpp"

#include <cmath>

namespace chaserig::acquisition {

std::array<double, 3> FrameMapping::point(const std::array<double, 3>& p) const {
  std::array<double, 3> out{};
  for (int r = 0; r < 3; ++r) out[r] = m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3];
  return out;
}

std::array<double, 4> FrameMapping::orientation(const std::array<double, 4>& q) const {
  // The rotation of the 3x3 block (its scale divided out) as a quaternion (Shepperd's method,
  // which picks the largest diagonal term so the square root never comes near zero).
  const double s = std::cbrt(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                             m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
  auto R = [&](int r, int c) { return m[r][c] / s; };
  const double trace = R(0, 0) + R(1, 1) + R(2, 2);
  std::array<double, 4> r{};  // w, x, y, z
  if (trace > 0) {
    const double k = 2 * std::sqrt(1 + trace);
    r = {k / 4, (R(2, 1) - R(1, 2)) / k, (R(0, 2) - R(2, 0)) / k, (R(1, 0) - R(0, 1)) / k};
  } else if (R(0, 0) > R(1, 1) && R(0, 0) > R(2, 2)) {
    const double k = 2 * std::sqrt(1 + R(0, 0) - R(1, 1) - R(2, 2));
    r = {(R(2, 1) - R(1, 2)) / k, k / 4, (R(0, 1) + R(1, 0)) / k, (R(0, 2) + R(2, 0)) / k};
  } else if (R(1, 1) > R(2, 2)) {
    const double k = 2 * std::sqrt(1 + R(1, 1) - R(0, 0) - R(2, 2));
    r = {(R(0, 2) - R(2, 0)) / k, (R(0, 1) + R(1, 0)) / k, k / 4, (R(1, 2) + R(2, 1)) / k};
  } else {
    const double k = 2 * std::sqrt(1 + R(2, 2) - R(0, 0) - R(1, 1));
    r = {(R(1, 0) - R(0, 1)) / k, (R(0, 2) + R(2, 0)) / k, (R(1, 2) + R(2, 1)) / k, k / 4};
  }
  // r * q (Hamilton product): first the device's orientation, then the frame change.
  return {r[0] * q[0] - r[1] * q[1] - r[2] * q[2] - r[3] * q[3],
          r[0] * q[1] + r[1] * q[0] + r[2] * q[3] - r[3] * q[2],
          r[0] * q[2] - r[1] * q[3] + r[2] * q[0] + r[3] * q[1],
          r[0] * q[3] + r[1] * q[2] - r[2] * q[1] + r[3] * q[0]};
}

}  // namespace chaserig::acquisition
