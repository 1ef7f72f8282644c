// What a fingertip-marker detector returns for one frame, and the interface the tracker drives:
// a detector searches a region of the frame (the predicted window, or all of it when lost).
#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace chaserig::acquisition::camera {

struct MarkerHit {
  cv::Point2d centre_px;  // OpenCV's convention: pixel (i, j) is centred at (i, j)
  double size_px = 0.0;   // the marker's diameter (blob) or side (tag) in pixels
};

// What the tracker expects: candidates whose size is more than `size_tolerance` times off
// `size_px` (either way) are not the marker, and of the rest the one nearest `near` (full-frame
// pixels) wins, else the one nearest the expected size, else the largest.
struct SearchHint {
  std::optional<cv::Point2d> near;
  std::optional<double> size_px;
  double size_tolerance = 2.0;
};

// Whether a candidate of `size_px` at `centre_px` can be the marker, and how well it fits
// (higher is better).
std::optional<double> candidate_score(const SearchHint& hint, cv::Point2d centre_px,
                                      double size_px);

class MarkerDetector {
 public:
  virtual ~MarkerDetector() = default;
  // The marker inside `region` of `frame` (BGR or grey 8-bit), in full-frame pixels, or nullopt.
  virtual std::optional<MarkerHit> find(const cv::Mat& frame, const cv::Rect& region,
                                        const SearchHint& hint) = 0;
};

}  // namespace chaserig::acquisition::camera
