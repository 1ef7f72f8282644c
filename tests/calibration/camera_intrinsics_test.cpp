// Camera intrinsics from rendered views of a tag board through a known distorted camera: focal
// lengths and principal point within 1 %, a corrupted view dropped, too few views refused.
#include "calibration/camera_intrinsics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "fitting/core/random.hpp"
#include "synthetic_camera.hpp"

namespace chaserig::calibration {
namespace {

CameraModel true_camera() {
  CameraModel camera;
  camera.width = 640;
  camera.height = 480;
  camera.K = cv::Matx33d(540, 0, 324.5, 0, 536, 235.0, 0, 0, 1);
  camera.dist = {-0.24, 0.09, 0.0008, -0.0005, 0.0};
  return camera;
}

PatternLayout board() {
  const TagFamily family("tag36h11");
  GridSpec grid;
  grid.rows = 5;
  grid.cols = 7;
  grid.tag_px = 160;  // 32 mm tags, 20 px modules
  return layout_grid(DisplayGeometry{1500, 1100, 0.30, 0.22}, family, grid);
}

// Views from around the board: tilted 0-30 degrees in different directions, some rolled.
std::vector<std::vector<TagDetection>> board_views() {
  static const std::vector<std::vector<TagDetection>> views = [] {
    const synthetic::RayGrid grid(true_camera(), 2);
    const PatternLayout layout = board();
    const cv::Mat texture = render_layout(layout);
    const Eigen::Vector3d centre(0.15, 0.11, 0.0);
    const Eigen::Vector3d offsets[] = {
        {0, 0, 0.40},        {0.17, 0.0, 0.36},  {-0.17, 0.04, 0.36}, {0.0, 0.18, 0.36},
        {0.02, -0.17, 0.37}, {0.14, 0.13, 0.38}, {-0.13, -0.12, 0.35}};
    DetectorOptions options;
    options.decimate = 1.0;
    const TagDetector detector(options);
    std::vector<std::vector<TagDetection>> out;
    unsigned seed = 1;
    for (const auto& offset : offsets) {
      Eigen::Matrix4d T_board_from_camera = synthetic::look_at(centre + offset, centre);
      const double roll = 0.3 * (static_cast<double>(seed % 3) - 1.0);
      const Eigen::Matrix3d spin =
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T_board_from_camera.topLeftCorner<3, 3>() = T_board_from_camera.topLeftCorner<3, 3>() * spin;
      synthetic::RenderOptions render;
      render.seed = seed++;
      out.push_back(detector.detect(
          synthetic::render_view(grid, layout, texture, T_board_from_camera.inverse(), render)));
    }
    return out;
  }();
  return views;
}

TEST(CameraIntrinsics, RecoversFocalLengthsAndPrincipalPointWithinOnePercent) {
  const auto views = board_views();
  for (const auto& v : views) ASSERT_GE(v.size(), 20u);
  const auto result = calibrate_intrinsics(board(), views, {640, 480});
  const CameraModel truth = true_camera();
  EXPECT_NEAR(result.camera.K(0, 0), truth.K(0, 0), 0.01 * truth.K(0, 0));
  EXPECT_NEAR(result.camera.K(1, 1), truth.K(1, 1), 0.01 * truth.K(1, 1));
  EXPECT_NEAR(result.camera.K(0, 2), truth.K(0, 2), 0.01 * truth.K(0, 2));
  EXPECT_NEAR(result.camera.K(1, 2), truth.K(1, 2), 0.01 * truth.K(1, 2));
  EXPECT_NEAR(result.camera.dist[0], truth.dist[0], 0.02);
  EXPECT_LT(result.camera.rms_px, 0.3);
  EXPECT_EQ(result.view_rms_px.size(), views.size());
  EXPECT_TRUE(result.dropped_views.empty());
  std::printf("fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f rms %.3f px\n", result.camera.K(0, 0),
              result.camera.K(1, 1), result.camera.K(0, 2), result.camera.K(1, 2),
              result.camera.dist[0], result.camera.rms_px);
}

TEST(CameraIntrinsics, DropsAViewWithBadCorners) {
  auto views = board_views();
  Rng rng(3);
  for (auto& det : views[3]) {
    for (auto& c : det.corners_px) {
      const double du = rng.normal(0.0, 4.0),
                   dv = rng.normal(0.0, 4.0);  // in this order on every compiler
      c += cv::Point2d(du, dv);
    }
  }
  const auto result = calibrate_intrinsics(board(), views, {640, 480});
  ASSERT_EQ(result.dropped_views, std::vector<int>{3});
  EXPECT_NEAR(result.camera.K(0, 0), true_camera().K(0, 0), 0.01 * true_camera().K(0, 0));
}

TEST(CameraIntrinsics, RefusesTooFewViews) {
  // Two views seeing the whole board, and an image without tags.
  std::vector<std::vector<TagDetection>> views(3);
  for (size_t v = 0; v < 2; ++v) {
    for (const auto& tag : board().tags) {
      TagDetection det;
      det.id = tag.id;
      for (size_t k = 0; k < 4; ++k)
        det.corners_px[k] = {tag.corners_px[k][0] / 3,
                             tag.corners_px[k][1] / 3 + static_cast<double>(v)};
      views[v].push_back(det);
    }
  }
  try {
    calibrate_intrinsics(board(), views, {640, 480});
    ADD_FAILURE() << "two views accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("2 usable views of 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chaserig::calibration
