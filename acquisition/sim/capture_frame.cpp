// The capture frame's rotation from three angles, and the screen-to-capture mapping.
#include "acquisition/sim/capture_frame.hpp"

#include <cmath>

namespace chaserig::acquisition {

CaptureFrame::CaptureFrame(const Vec3& origin_m, double rx_rad, double ry_rad, double rz_rad)
    : origin_m_(origin_m) {
  const double cx = std::cos(rx_rad), sx = std::sin(rx_rad);
  const double cy = std::cos(ry_rad), sy = std::sin(ry_rad);
  const double cz = std::cos(rz_rad), sz = std::sin(rz_rad);
  // R = Rz Ry Rx; its columns are the capture axes in the screen frame, so R^T's rows are.
  const double R[3][3] = {{cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx},
                          {sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx},
                          {-sy, cy * sx, cy * cx}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rows_[static_cast<size_t>(i)][static_cast<size_t>(j)] = R[j][i];
  }
}

Vec3 CaptureFrame::from_screen(const Vec3& p_screen) const {
  const Vec3 d = p_screen - origin_m_;
  Vec3 out{};
  for (size_t i = 0; i < 3; ++i) {
    out[i] = rows_[i][0] * d[0] + rows_[i][1] * d[1] + rows_[i][2] * d[2];
  }
  return out;
}

}  // namespace chaserig::acquisition
