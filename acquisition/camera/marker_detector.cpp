// How a detector ranks its candidates against what the tracker expects.
#include "acquisition/camera/marker_detector.hpp"

#include <cmath>

namespace chaserig::acquisition::camera {

std::optional<double> candidate_score(const SearchHint& hint, cv::Point2d centre_px,
                                      double size_px) {
  if (hint.size_px && (size_px * hint.size_tolerance < *hint.size_px ||
                       size_px > hint.size_tolerance * *hint.size_px)) {
    return std::nullopt;
  }
  if (hint.near) return -std::hypot(centre_px.x - hint.near->x, centre_px.y - hint.near->y);
  if (hint.size_px) return -std::abs(std::log(size_px / *hint.size_px));
  return size_px;
}

}  // namespace chaserig::acquisition::camera
