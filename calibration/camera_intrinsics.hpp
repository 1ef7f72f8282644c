// Camera intrinsics from views of a printed AprilTag board: OpenCV calibrateCamera with standard
// deviations over every detected tag corner, outlier views dropped, and the fit's own report.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "calibration/camera_model.hpp"
#include "calibration/pattern_layout.hpp"
#include "calibration/tag_detector.hpp"

namespace chaserig::calibration {

struct IntrinsicsOptions {
  int min_tags_per_view = 4;  // views with fewer board tags are not used
  int min_views = 3;
  // A view whose RMS is over max(this, 3 x median view RMS) is dropped and the fit repeated.
  double max_view_rms_px = 1.0;
  // k3 only matters at radii few views reach; fitted freely from a handful of views it trades off
  // against k2 and follows noise (issue #12: k2 0.70, k3 -5.5 for a lens without distortion).
  bool fix_k3 = true;
};

struct IntrinsicsResult {
  CameraModel camera;               // rms_px over the views kept
  std::vector<int> view_index;      // input index of each view used in the fit
  std::vector<double> view_rms_px;  // per used view, same order, from the final fit
  std::vector<int> dropped_views;   // input indices dropped as outliers
  std::vector<int> skipped_views;   // input indices with too few board tags
  // Standard deviations, coverage of the image by the kept views' corners, and warnings (the
  // implausible_intrinsics doubts, then the coverage advice).
  CameraFitReport report;
};

// `views[i]`: the detections in image i; `board`: the board's layout (corners_m in the board
// plane). Throws std::runtime_error when fewer than min_views views have enough board tags.
IntrinsicsResult calibrate_intrinsics(const PatternLayout& board,
                                      const std::vector<std::vector<TagDetection>>& views,
                                      cv::Size image_size, const IntrinsicsOptions& options = {});

}  // namespace chaserig::calibration
