// A bright or coloured fingertip marker: a brightness or HSV threshold, connected components,
// size and shape gates, and a sub-pixel centroid weighted by how far each pixel is over the edge.
#pragma once

#include <optional>
#include <string>

#include "acquisition/camera/marker_detector.hpp"

namespace chaserig::acquisition::camera {

struct BlobOptions {
  // Brightness mode (no hue given): a pixel belongs to the marker at grey level >= threshold.
  // The default suits a plain white marker in a dim room.
  double threshold = 160.0;
  // Colour mode: hue range in degrees (0-360, may wrap: 340-20 is red), with the saturation and
  // value (0-255) a marker pixel must reach.
  std::optional<std::pair<double, double>> hue_deg;
  double min_saturation = 80.0;
  double min_value = 60.0;
  double min_diameter_px = 3.0;    // smaller blobs are noise
  double max_diameter_px = 120.0;  // larger ones are a lamp, a sleeve, the screen
  // Shape gate: a marker is round, so its area fills most of its bounding box and the box is
  // nearly square; a cable or an edge of light is neither.
  double min_fill = 0.5;
  double max_aspect = 2.5;
};

class BlobDetector final : public MarkerDetector {
 public:
  explicit BlobDetector(BlobOptions options = {});
  std::optional<MarkerHit> find(const cv::Mat& frame, const cv::Rect& region,
                                const SearchHint& hint) override;

 private:
  void make_mask(const cv::Mat& roi);

  BlobOptions options_;
  cv::Mat grey_, hsv_, mask_, labels_, stats_, centroids_;  // reused across frames
};

// "H1-H2" in degrees, e.g. "100-140" (green) or "340-20" (red, wrapping); throws
// std::invalid_argument naming `where`.
std::pair<double, double> parse_hue_range(const std::string& text, const std::string& where);

}  // namespace chaserig::acquisition::camera
