// How well the calibration views cover the image: detected corners counted in a 3 x 3 grid of
// image cells, the cells with too few named, and what to tell the operator.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace chaserig::calibration {

struct ViewCoverage {
  static constexpr int kRows = 3, kCols = 3;
  std::vector<int> corners;         // per cell, row-major from the top-left
  std::vector<std::string> sparse;  // names of the cells with too few, in that order
  // "" when every cell is covered, else e.g. "add views with the board in the top-left and
  // left of the image".
  std::string advice() const;
};

// "top-left", "top", "top-right", "left", "centre", ... for cell (row, col) of the grid.
std::string cell_name(int row, int col);

// A cell is sparse when it holds fewer than a quarter of the corners an even spread would put in
// it: distortion is fitted from where the corners are, and the image corners matter most.
ViewCoverage view_coverage(const std::vector<std::vector<cv::Point2f>>& image_points,
                           cv::Size image_size);

}  // namespace chaserig::calibration
