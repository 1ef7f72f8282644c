// Counting corners per image cell and naming the cells that need more views.
#include "calibration/view_coverage.hpp"

#include <algorithm>

namespace chaserig::calibration {

std::string cell_name(int row, int col) {
  static const char* const kNames[ViewCoverage::kRows][ViewCoverage::kCols] = {
      {"top-left", "top", "top-right"},
      {"left", "centre", "right"},
      {"bottom-left", "bottom", "bottom-right"}};
  return kNames[row][col];
}

std::string ViewCoverage::advice() const {
  if (sparse.empty()) return "";
  std::string out = "add views with the board in the ";
  for (size_t i = 0; i < sparse.size(); ++i) {
    if (i > 0) out += i + 1 == sparse.size() ? " and " : ", ";
    out += sparse[i];
  }
  out += " of the image";
  return out;
}

ViewCoverage view_coverage(const std::vector<std::vector<cv::Point2f>>& image_points,
                           cv::Size image_size) {
  ViewCoverage out;
  out.corners.assign(ViewCoverage::kRows * ViewCoverage::kCols, 0);
  int total = 0;
  for (const auto& view : image_points) {
    for (const auto& p : view) {
      const double u = p.x / static_cast<double>(image_size.width);
      const double v = p.y / static_cast<double>(image_size.height);
      const int col =
          std::clamp(static_cast<int>(u * ViewCoverage::kCols), 0, ViewCoverage::kCols - 1);
      const int row =
          std::clamp(static_cast<int>(v * ViewCoverage::kRows), 0, ViewCoverage::kRows - 1);
      ++out.corners[static_cast<size_t>(row * ViewCoverage::kCols + col)];
      ++total;
    }
  }
  const double even = static_cast<double>(total) / static_cast<double>(out.corners.size());
  for (int r = 0; r < ViewCoverage::kRows; ++r) {
    for (int c = 0; c < ViewCoverage::kCols; ++c) {
      if (out.corners[static_cast<size_t>(r * ViewCoverage::kCols + c)] < even / 4) {
        out.sparse.push_back(cell_name(r, c));
      }
    }
  }
  return out;
}

}  // namespace chaserig::calibration
