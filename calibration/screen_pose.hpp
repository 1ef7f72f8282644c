// The camera's pose relative to the screen from on-screen AprilTags: a planar PnP over every tag
// corner of every image, with residuals measured on the screen plane in millimetres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calibration/camera_model.hpp"
#include "calibration/pattern_layout.hpp"
#include "calibration/tag_detector.hpp"

namespace chaserig::calibration {

struct ScreenPoseOptions {
  int min_tags = 4;  // matched tags over all images
  // After a first fit, tags with a corner further than max(this, 5 x median) off are dropped.
  double tag_outlier_mm = 3.0;
};

struct ScreenPose {
  Eigen::Matrix4d T_screen_from_camera = Eigen::Matrix4d::Identity();
  std::vector<double> residuals_mm;  // per corner used: camera ray meets screen plane vs layout
  double rms_mm = 0.0;
  int corners_used = 0;
  std::vector<int> dropped_tag_ids;  // outlier detections (one entry per dropped detection)
  double distance_m = 0.0;           // camera centre to the screen plane
};

// `views`: the detections of each image (same camera, same pose). Throws std::runtime_error when
// a detected id is not in the layout (a different pattern is on screen), or too few tags match.
ScreenPose estimate_screen_pose(const CameraModel& camera, const PatternLayout& layout,
                                const std::vector<std::vector<TagDetection>>& views,
                                const ScreenPoseOptions& options = {});

// Where the camera rays through `pixels` meet the screen plane z = 0 (screen metres, x and y).
std::vector<Point2> rays_on_screen(const CameraModel& camera,
                                   const Eigen::Matrix4d& T_screen_from_camera,
                                   const std::vector<cv::Point2d>& pixels);

}  // namespace chaserig::calibration
