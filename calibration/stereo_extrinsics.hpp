// Where a second camera sits relative to the first, from views of the printed AprilTag board
// seen by both at once: OpenCV stereoCalibrate with each camera's intrinsics fixed (calibrated
// first), over the corners of the tags both cameras decoded in each pair.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "calibration/camera_model.hpp"
#include "calibration/pattern_layout.hpp"
#include "calibration/tag_detector.hpp"

namespace chaserig::calibration {

struct StereoExtrinsics {
  cv::Matx33d R = cv::Matx33d::eye();  // x_right = R x_left + T, metres
  cv::Vec3d T{0, 0, 0};
  double rms_px = 0.0;             // reprojection RMS over both cameras' corners
  std::vector<int> pairs_used;     // input index of each pair used
  std::vector<int> pairs_skipped;  // fewer than 4 board tags seen by both
};

// `left[i]` and `right[i]` are the detections in the i-th simultaneous pair of images. Throws
// std::runtime_error when fewer than 3 pairs show at least 4 board tags in both.
StereoExtrinsics calibrate_stereo(const PatternLayout& board, const CameraModel& left,
                                  const CameraModel& right,
                                  const std::vector<std::vector<TagDetection>>& left_views,
                                  const std::vector<std::vector<TagDetection>>& right_views);

}  // namespace chaserig::calibration
