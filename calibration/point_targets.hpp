// Where point-touch calibration shows its targets: a grid over the display inside a margin, in the
// screen frame, ordered row by row from the top-left so successive targets are apart.
#pragma once

#include <array>
#include <vector>

#include "calibration/display_geometry.hpp"

namespace chaserig::calibration {

// `count` targets (at least 3) on a grid of about the display's aspect ratio; a last row that is
// not full is centred. Throws std::invalid_argument when the margin leaves no room.
std::vector<std::array<double, 2>> point_targets(const DisplayGeometry& display, int count,
                                                 double margin_m);

}  // namespace chaserig::calibration
