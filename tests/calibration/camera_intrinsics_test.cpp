// Camera intrinsics from rendered views of a tag board through a known camera: focal lengths and
// principal point within 1 %, k3 held at 0 unless asked, standard deviations and coverage
// reported, a corrupted view dropped, too few views refused.
#include "calibration/camera_intrinsics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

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

// Board poses from camera positions around it (board frame), each rolled about its axis.
std::vector<Eigen::Matrix4d> board_poses(const std::vector<Eigen::Vector3d>& offsets) {
  const Eigen::Vector3d centre(0.15, 0.11, 0.0);
  std::vector<Eigen::Matrix4d> out;
  for (size_t i = 0; i < offsets.size(); ++i) {
    Eigen::Matrix4d T_board_from_camera = synthetic::look_at(centre + offsets[i], centre);
    const double roll = 0.3 * (static_cast<double>((i + 1) % 3) - 1.0);
    const Eigen::Matrix3d spin =
        Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_board_from_camera.topLeftCorner<3, 3>() = T_board_from_camera.topLeftCorner<3, 3>() * spin;
    out.push_back(T_board_from_camera.inverse());
  }
  return out;
}

// The detections of the board rendered through `camera` from each pose (seeded noise per view).
std::vector<std::vector<TagDetection>> render_views(const CameraModel& camera,
                                                    const std::vector<Eigen::Matrix4d>& poses) {
  const synthetic::RayGrid grid(camera, 2);
  const PatternLayout layout = board();
  const cv::Mat texture = render_layout(layout);
  DetectorOptions options;
  options.decimate = 1.0;
  const TagDetector detector(options);
  std::vector<std::vector<TagDetection>> out;
  unsigned seed = 1;
  for (const auto& T_camera_from_board : poses) {
    synthetic::RenderOptions render;
    render.seed = seed++;
    out.push_back(detector.detect(
        synthetic::render_view(grid, layout, texture, T_camera_from_board, render)));
  }
  return out;
}

// Views from around the board: tilted 0-30 degrees in different directions, some rolled.
std::vector<std::vector<TagDetection>> board_views() {
  static const std::vector<std::vector<TagDetection>> views =
      render_views(true_camera(), board_poses({{0, 0, 0.40},
                                               {0.17, 0.0, 0.36},
                                               {-0.17, 0.04, 0.36},
                                               {0.0, 0.18, 0.36},
                                               {0.02, -0.17, 0.37},
                                               {0.14, 0.13, 0.38},
                                               {-0.13, -0.12, 0.35}}));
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

// Issue #12: eight views of a lens without distortion as a new user takes them, the board held
// near the middle of the image. Fitted freely, k2 and k3 follow noise (and are flagged as
// uncertain); with k3 held at 0, k1 and k2 stay near their true 0. Either way the empty image
// corners are named.
TEST(CameraIntrinsics, HoldsK3AtZeroAndReportsStandardDeviations) {
  CameraModel truth = true_camera();
  truth.dist = cv::Vec<double, 5>::all(0.0);
  const auto views = render_views(truth, board_poses({{0, 0, 0.5},
                                                      {0.05, 0.0, 0.5},
                                                      {-0.05, 0.03, 0.5},
                                                      {0.0, 0.05, 0.5},
                                                      {0.02, -0.05, 0.5},
                                                      {0.05, 0.05, 0.5},
                                                      {-0.05, -0.05, 0.5},
                                                      {0.05, -0.03, 0.5}}));
  IntrinsicsOptions free_k3;
  free_k3.fix_k3 = false;
  const auto before = calibrate_intrinsics(board(), views, {640, 480}, free_k3);
  const auto after = calibrate_intrinsics(board(), views, {640, 480});
  std::printf("free k3:  k1 %.4f k2 %.4f k3 %.4f, %zu warnings\n", before.camera.dist[0],
              before.camera.dist[1], before.camera.dist[4], before.report.warnings.size());
  std::printf("fixed k3: k1 %.4f k2 %.4f k3 %.4f, %zu warnings\n", after.camera.dist[0],
              after.camera.dist[1], after.camera.dist[4], after.report.warnings.size());
  for (const auto& w : before.report.warnings) std::printf("  free: %s\n", w.c_str());
  for (const auto& w : after.report.warnings) std::printf("  fixed: %s\n", w.c_str());

  const auto mentions = [](const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  EXPECT_FALSE(before.report.k3_fixed);
  EXPECT_GT(before.report.std_dev[8], 0.0);
  EXPECT_TRUE(mentions(before.report.warnings, "k3 = "));
  EXPECT_TRUE(after.report.k3_fixed);
  EXPECT_EQ(after.camera.dist[4], 0.0);
  EXPECT_EQ(after.report.std_dev[8], 0.0);
  EXPECT_LT(std::abs(after.camera.dist[0]), 0.01);
  EXPECT_LT(std::abs(after.camera.dist[1]), 0.03);
  EXPECT_FALSE(mentions(after.report.warnings, "k2 = "));
  EXPECT_EQ(after.report.coverage.advice(),
            "add views with the board in the top-left, top-right, bottom-left and bottom-right of "
            "the image");
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_GT(after.report.std_dev[i], 0.0) << kIntrinsicNames[i];
    EXPECT_TRUE(std::isfinite(after.report.std_dev[i])) << kIntrinsicNames[i];
  }
  // fx's uncertainty is honest: the truth within 3 standard deviations.
  EXPECT_NEAR(after.camera.K(0, 0), truth.K(0, 0), 3 * after.report.std_dev[0]);
}

// A board only ever seen in the image's right half: the left column is named as needing views.
TEST(CameraIntrinsics, NamesTheImageCellsNoViewReached) {
  const CameraModel camera = true_camera();
  const PatternLayout layout = board();
  std::vector<std::vector<TagDetection>> views;
  Rng rng(5);
  for (const double dv : {-0.1, 0.0, 0.1}) {
    for (const double tilt : {-0.3, 0.3}) {
      // From 0.9 m the board is 180 px wide; aimed 0.24 m to its left, it sits right of centre.
      const Eigen::Vector3d centre(0.15, 0.11, 0.0);
      const Eigen::Vector3d aim = centre + Eigen::Vector3d(-0.26, dv, 0.0);
      const Eigen::Matrix4d T_camera_from_board =
          synthetic::look_at(aim + Eigen::Vector3d(tilt, 0.3 * tilt, 0.9), aim).inverse();
      const Eigen::Matrix3d R = T_camera_from_board.topLeftCorner<3, 3>();
      cv::Mat rvec;
      cv::Rodrigues(cv::Matx33d(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                R(2, 1), R(2, 2)),
                    rvec);
      const cv::Vec3d tvec(T_camera_from_board(0, 3), T_camera_from_board(1, 3),
                           T_camera_from_board(2, 3));
      std::vector<TagDetection> view;
      for (const auto& tag : layout.tags) {
        std::vector<cv::Point3d> object;
        for (const auto& c : tag.corners_m) object.emplace_back(c[0], c[1], 0.0);
        std::vector<cv::Point2d> image;
        cv::projectPoints(object, rvec, tvec, camera.K, camera.dist, image);
        TagDetection det;
        det.id = tag.id;
        for (size_t k = 0; k < 4; ++k) {
          const double du = rng.normal(0.0, 0.1), dv2 = rng.normal(0.0, 0.1);
          det.corners_px[k] = image[k] + cv::Point2d(du, dv2);
        }
        view.push_back(det);
      }
      views.push_back(view);
    }
  }
  const auto result = calibrate_intrinsics(layout, views, {640, 480});
  const auto& sparse = result.report.coverage.sparse;
  for (const char* cell : {"top-left", "left", "bottom-left"}) {
    EXPECT_NE(std::find(sparse.begin(), sparse.end(), cell), sparse.end()) << cell;
  }
  for (const char* cell : {"top-right", "right", "bottom-right"}) {
    EXPECT_EQ(std::find(sparse.begin(), sparse.end(), cell), sparse.end()) << cell;
  }
  EXPECT_EQ(result.report.coverage.corners[3], 0);  // the left cell
  const std::string advice = result.report.coverage.advice();
  EXPECT_NE(advice.find("add views with the board in the top-left"), std::string::npos) << advice;
  EXPECT_NE(advice.find("bottom-left"), std::string::npos) << advice;
  EXPECT_EQ(result.report.warnings.back(), advice);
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
