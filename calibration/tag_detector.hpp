// AprilTag detection with libapriltag 3.3, returning corners in OpenCV's pixel convention.
// Corner order and pixel convention are documented on TagDetection; every other file relies on
// them.
#pragma once

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/tag_family.hpp"

struct apriltag_detector;

namespace chaserig::calibration {

struct DetectorOptions {
  std::string family = "tag36h11";
  // Quads are found on an image decimated by this factor (libapriltag's default, 2); decoding and
  // edge refinement still use the full image.
  double decimate = 2.0;
  int threads = 1;
  bool refine_edges = true;
  double blur_sigma = 0.0;  // Gaussian blur before quad search, px; helps very noisy images
  double decode_sharpening = 0.25;
  int max_hamming = 2;  // bits corrected when decoding; more raises false positives
};

// One decoded tag.
//
// corners_px: the four corners of the tag's black-border square (for reversed-border families,
// the square at `border_modules`), in the order libapriltag reports them: seen on an upright tag
// (as apriltag_to_image draws it, v down), corner 0 is bottom-left, 1 bottom-right, 2 top-right,
// 3 top-left: counter-clockwise on screen.
//
// Pixel convention: OpenCV's, the centre of pixel (i, j) is at (u, v) = (i, j); the image spans
// [-0.5, width - 0.5]. libapriltag 3.3 reports corners with pixel (i, j) centred at (i + 0.5,
// j + 0.5), so its coordinates are 0.5 px larger; the detector subtracts kAprilTagToOpenCvPx.
// (Display layouts keep libapriltag's continuous convention: see PatternLayout.)
struct TagDetection {
  int id = 0;
  int hamming = 0;
  double decision_margin = 0.0;
  std::array<cv::Point2d, 4> corners_px;
  cv::Point2d center_px;
};

// Offset from libapriltag 3.3 coordinates to OpenCV's: opencv = apriltag - kAprilTagToOpenCvPx.
inline constexpr double kAprilTagToOpenCvPx = 0.5;

class TagDetector {
 public:
  explicit TagDetector(const DetectorOptions& options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // `gray` must be CV_8UC1 (throws std::invalid_argument otherwise). Detections come sorted by id,
  // then by the corner-0 position, so results are deterministic for a given image.
  std::vector<TagDetection> detect(const cv::Mat& gray) const;

  const TagFamily& family() const { return family_; }
  const DetectorOptions& options() const { return options_; }

 private:
  DetectorOptions options_;
  TagFamily family_;
  apriltag_detector* detector_;
};

// Reads an image file as 8-bit grey; throws std::runtime_error naming the file if unreadable.
cv::Mat read_gray_image(const std::string& path);

}  // namespace chaserig::calibration
