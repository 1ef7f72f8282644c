// Screen pose from a rendered on-screen tag grid seen by a known, distorted camera at 0.6-1.2 m:
// the recovered pose must be within 1 mm and 0.1 degree, and bad layouts must be refused.
#include "calibration/screen_pose.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "calibration/layout_json.hpp"
#include "calibration/tag_detector.hpp"
#include "synthetic_camera.hpp"

namespace chaserig::calibration {
namespace {

CameraModel test_camera() {
  CameraModel camera;
  camera.width = 960;
  camera.height = 540;
  camera.K = cv::Matx33d(820, 0, 483.5, 0, 818, 266.0, 0, 0, 1);
  camera.dist = {-0.11, 0.06, 0.0006, -0.0004, 0.0};
  return camera;
}

// A 40-inch 1920x1080 screen showing a 6 x 10 grid.
PatternLayout screen_layout() {
  const DisplayGeometry display{1920, 1080, 0.8856, 0.4982};
  const TagFamily family("tag36h11");
  return layout_grid(display, family, fill_grid(display, family, 6, 10, 40));
}

double rotation_error_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d d = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return Eigen::AngleAxisd(d).angle() * 180.0 / M_PI;
}

struct PoseCase {
  double distance_m;
  double side_m;  // camera offset along screen x, giving an oblique view
  double up_m;
};

// One test over all distances: the camera's ray grid is the slow part and is built once.
TEST(ScreenPose, RecoversCameraPoseWithinOneMillimetreAndATenthDegreeAt06To12m) {
  const CameraModel camera = test_camera();
  const synthetic::RayGrid grid(camera, 2);
  const PatternLayout layout = screen_layout();
  const cv::Mat texture = render_layout(layout);
  // Decimation biases small tags' corners by up to 0.05 px; calibration detects at full resolution.
  DetectorOptions options;
  options.decimate = 1.0;
  const TagDetector detector(options);
  for (const auto& c : {PoseCase{0.6, 0.0, 0.0}, PoseCase{0.8, 0.25, 0.1},
                        PoseCase{1.0, -0.3, -0.15}, PoseCase{1.2, 0.4, 0.2}}) {
    SCOPED_TRACE(c.distance_m);
    const Eigen::Vector3d centre(layout.display.width_m / 2, layout.display.height_m / 2, 0);
    const Eigen::Matrix4d truth =
        synthetic::look_at(centre + Eigen::Vector3d(c.side_m, c.up_m, c.distance_m),
                           centre + Eigen::Vector3d(0.03, -0.02, 0));
    const cv::Mat image =
        synthetic::render_view(grid, layout, texture, truth.inverse(), synthetic::RenderOptions{});
    const auto detections = detector.detect(image);
    ASSERT_GE(detections.size(), 20u);

    const ScreenPose pose = estimate_screen_pose(camera, layout, {detections});
    const double position_error_mm =
        1e3 *
        (pose.T_screen_from_camera.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm();
    std::printf("%.1f m: position error %.3f mm, rotation error %.4f deg, rms %.3f mm, %zu tags\n",
                c.distance_m, position_error_mm,
                rotation_error_deg(pose.T_screen_from_camera, truth), pose.rms_mm,
                detections.size());
    EXPECT_LT(position_error_mm, 1.0);
    EXPECT_LT(rotation_error_deg(pose.T_screen_from_camera, truth), 0.1);
    EXPECT_LT(pose.rms_mm, 1.0);
    EXPECT_NEAR(pose.distance_m, truth(2, 3), 1e-3);
    // A tag cut by the image edge can decode (with bit errors) on a wrong quad; the fit drops it.
    EXPECT_LE(pose.dropped_tag_ids.size(), 1u);
    EXPECT_EQ(pose.corners_used,
              4 * static_cast<int>(detections.size() - pose.dropped_tag_ids.size()));
  }
}

TEST(ScreenPose, RefusesDetectionsNotInTheLayout) {
  const CameraModel camera = test_camera();
  PatternLayout layout = screen_layout();
  TagDetection stray;
  stray.id = 400;
  EXPECT_THROW(
      {
        try {
          estimate_screen_pose(camera, layout, {{stray}});
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("400"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("not in the layout"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
}

TEST(ScreenPose, RefusesTooFewTags) {
  const CameraModel camera = test_camera();
  const PatternLayout layout = screen_layout();
  TagDetection one;
  one.id = 3;
  EXPECT_THROW(estimate_screen_pose(camera, layout, {{one}}), std::runtime_error);
  EXPECT_THROW(estimate_screen_pose(camera, layout, {}), std::runtime_error);
}

}  // namespace
}  // namespace chaserig::calibration
