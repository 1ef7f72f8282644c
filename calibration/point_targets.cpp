// The calibration target grid: columns and rows from the display's aspect ratio.
#include "calibration/point_targets.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace chaserig::calibration {

std::vector<std::array<double, 2>> point_targets(const DisplayGeometry& display, int count,
                                                 double margin_m) {
  if (count < 3)
    throw std::invalid_argument("point targets: need at least 3, got " + std::to_string(count));
  const double w = display.width_m - 2 * margin_m, h = display.height_m - 2 * margin_m;
  if (!(w > 0 && h > 0)) {
    throw std::invalid_argument("point targets: a margin of " + std::to_string(margin_m * 1e3) +
                                " mm leaves no room on a " + std::to_string(display.width_m * 1e3) +
                                " x " + std::to_string(display.height_m * 1e3) + " mm display");
  }
  // The rows whose spacing is closest to the columns'; at least two, so the points span a plane.
  int rows = 2;
  double best = INFINITY;
  for (int r = 2; r < count; ++r) {
    const int c = (count + r - 1) / r;
    const double dx = c > 1 ? w / (c - 1) : w, dy = h / (r - 1);
    const double mismatch = std::abs(std::log(dx / dy));
    if (mismatch < best - 1e-9) best = mismatch, rows = r;
  }
  const int cols = (count + rows - 1) / rows;
  std::vector<std::array<double, 2>> out;
  for (int r = 0; r < rows; ++r) {
    const int in_row = std::min(cols, count - r * cols);
    if (in_row <= 0) break;
    const double y = display.height_m - margin_m - h * r / (rows - 1);
    for (int c = 0; c < in_row; ++c) {
      // A short last row sits centred under the full ones.
      const double slot = c + (cols - in_row) / 2.0;
      const double x = cols == 1 ? display.width_m / 2 : margin_m + w * slot / (cols - 1);
      out.push_back({x, y});
    }
  }
  return out;
}

}  // namespace chaserig::calibration
