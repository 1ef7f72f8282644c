// The board and calibrate commands end to end, in-process: files in, files out, exit codes and
// errors as the operator sees them.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "calibration/calibration_file.hpp"
#include "calibration/camera_model.hpp"
#include "calibration/layout_json.hpp"
#include "experiments/commands.hpp"
#include "synthetic_camera.hpp"

namespace chaserig::calibration {
namespace {
namespace fs = std::filesystem;

fs::path work_dir() {
  const fs::path dir = fs::temp_directory_path() / "chaserig_calibrate_command_test";
  fs::create_directories(dir);
  return dir;
}

// Runs one chaserig command line; returns the exit code main() would give, mapped as main maps.
int run(const std::string& line) {
  CLI::App app;
  app.require_subcommand(1);
  for (const auto& add : experiments::all_commands()) add(app);
  try {
    app.parse(line);
  } catch (...) {
    const auto failure = experiments::failure_for(std::current_exception());
    std::cerr << "chaserig: error: " << failure.message << "\n";
    return failure.exit_code;
  }
  return experiments::kExitOk;
}

TEST(BoardCommand, WritesAPrintableBoardAndItsLayout) {
  const fs::path png = work_dir() / "board.png";
  ASSERT_EQ(run("board --rows 3 --cols 4 --tag-mm 40 --dpi 100 --out " + png.string()), 0);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  const PatternLayout layout = read_layout((work_dir() / "board.json").string());
  ASSERT_EQ(layout.tags.size(), 12u);
  EXPECT_EQ(image.cols, layout.display.width_px);
  const auto& c = layout.tags[0].corners_m;
  EXPECT_NEAR(c[1][0] - c[0][0], 0.040, 1e-12);  // tags are exactly tag-mm in board metres
  EXPECT_NEAR(c[3][1] - c[0][1], 0.040, 1e-12);
  EXPECT_EQ(run("board --rows 0 --cols 4 --tag-mm 40 --out " + png.string()),
            experiments::kExitUsage);
}

struct ScreenScene {
  CameraModel camera;
  PatternLayout layout;
  Eigen::Matrix4d T_screen_from_camera;
};

// Rendered once per test run (the slow part); every test reads the same files.
const ScreenScene& write_screen_scene(const fs::path& dir) {
  static const ScreenScene scene = [&dir] {
    ScreenScene s;
    s.camera.width = 800;
    s.camera.height = 450;
    s.camera.K = cv::Matx33d(700, 0, 401, 0, 700, 226, 0, 0, 1);
    s.camera.dist = {-0.08, 0.03, 0.0, 0.0, 0.0};
    const DisplayGeometry display{1920, 1080, 0.8856, 0.4982};
    const TagFamily family("tag36h11");
    s.layout = layout_grid(display, family, fill_grid(display, family, 5, 8, 40));
    const Eigen::Vector3d centre(0.44, 0.25, 0.0);
    s.T_screen_from_camera = synthetic::look_at(centre + Eigen::Vector3d(0.2, 0.1, 0.9), centre);
    const synthetic::RayGrid grid(s.camera, 2);
    const cv::Mat image = synthetic::render_view(grid, s.layout, render_layout(s.layout),
                                                 s.T_screen_from_camera.inverse(), {});
    cv::imwrite((dir / "screen.png").string(), image);
    write_camera((dir / "camera.json").string(), s.camera);
    write_layout((dir / "layout.json").string(), s.layout);
    return s;
  }();
  return scene;
}

TEST(CalibrateScreen, WritesAPoseWithinAMillimetreAndChecksIt) {
  const fs::path dir = work_dir();
  const ScreenScene& scene = write_screen_scene(dir);
  const std::string calib = (dir / "screen_calib.json").string();
  fs::remove(calib);
  ASSERT_EQ(run("calibrate screen --camera " + (dir / "camera.json").string() + " --layout " +
                (dir / "layout.json").string() + " --images " + (dir / "screen.png").string() +
                " --out " + calib),
            0);
  const CalibrationFile file = read_calibration(calib);
  EXPECT_EQ(file.kind, "screen");
  EXPECT_LT(1e3 * (file.T_screen_from_capture.topRightCorner<3, 1>() -
                   scene.T_screen_from_camera.topRightCorner<3, 1>())
                      .norm(),
            1.0);
  EXPECT_LT(file.rms_mm, 1.0);
  EXPECT_EQ(file.residuals_mm.size(), 4 * scene.layout.tags.size());
  EXPECT_EQ(run("calibrate check " + calib), 0);
  EXPECT_EQ(run("calibrate check " + calib + " --max-rms-mm 0.001"), experiments::kExitFailure);
}

TEST(CalibrateScreen, RefusesALayoutThatDoesNotMatchTheScreen) {
  const fs::path dir = work_dir();
  const ScreenScene& scene = write_screen_scene(dir);
  PatternLayout other = scene.layout;
  for (auto& tag : other.tags) tag.id += 100;
  write_layout((dir / "other_layout.json").string(), other);
  EXPECT_EQ(run("calibrate screen --camera " + (dir / "camera.json").string() + " --layout " +
                (dir / "other_layout.json").string() + " --images " +
                (dir / "screen.png").string() + " --out " + (dir / "x.json").string()),
            experiments::kExitFailure);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

TEST(CalibrateScreen, RefusesAnImageWithoutTagsAndAWrongSizedImage) {
  const fs::path dir = work_dir();
  write_screen_scene(dir);
  cv::imwrite((dir / "blank.png").string(), cv::Mat(450, 800, CV_8UC1, cv::Scalar(128)));
  cv::imwrite((dir / "small.png").string(), cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)));
  const std::string common = "calibrate screen --camera " + (dir / "camera.json").string() +
                             " --layout " + (dir / "layout.json").string() + " --out " +
                             (dir / "x.json").string() + " --images ";
  EXPECT_EQ(run(common + (dir / "blank.png").string()), experiments::kExitFailure);
  EXPECT_EQ(run(common + (dir / "small.png").string()), experiments::kExitInput);
}

TEST(CalibratePoints, WritesAnAcceptedRegistrationAndRefusesAPoorOne) {
  const fs::path dir = work_dir();
  const std::string table = (dir / "points.csv").string();
  {
    std::ofstream out(table);
    out << "capture_x,capture_y,capture_z,screen_x,screen_y,screen_z\n";
    const double pts[][3] = {
        {0.1, 0.1, 0}, {0.7, 0.1, 0}, {0.1, 0.4, 0}, {0.7, 0.4, 0}, {0.4, 0.25, 0}};
    for (const auto& p : pts)
      out << p[0] - 0.3 << "," << p[2] + 0.5 << "," << p[1] << "," << p[0] << "," << p[1] << ","
          << p[2] << "\n";
  }
  const std::string calib = (dir / "points_calib.json").string();
  ASSERT_EQ(run("calibrate points --points " + table + " --out " + calib), 0);
  EXPECT_LT(read_calibration(calib).rms_mm, 1e-6);
  fs::remove(dir / "poor.json");
  std::ofstream(table, std::ios::app) << "0.1,0.5,0.25,0.4,0.28,0.0\n";  // 3 cm off
  EXPECT_EQ(run("calibrate points --points " + table + " --inlier-mm 50 --out " +
                (dir / "poor.json").string()),
            experiments::kExitFailure);
  EXPECT_FALSE(fs::exists(dir / "poor.json"));
}

TEST(CalibrateCheck, AnOutlierPointMakesThePoorVerdictAndIsNamed) {
  CalibrationFile file;
  file.kind = "points";
  file.residuals_mm = {1.1, 0.9, 1.3, 49.96, 1.0, 0.8, 1.2, 0.7, 1.0, 1.1};
  file.rms_mm = 1.05;  // over the inliers: the fit set point 4 aside
  file.created = "2026-01-01T00:00:00Z";
  file.device = "sim:";
  const std::string path = (work_dir() / "outlier_calib.json").string();
  write_calibration(path, file);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run("calibrate check " + path), experiments::kExitFailure);
  std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(out.find("quality: good"), std::string::npos) << out;
  EXPECT_NE(out.find("quality: poor (point 4 is 49.960 mm off"), std::string::npos) << out;
  testing::internal::CaptureStdout();
  EXPECT_EQ(run("calibrate check " + path + " --max-point-mm 60"), 0);
  out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("quality: good"), std::string::npos) << out;
}

TEST(CalibrateCheck, NamesTheFieldOfACorruptFile) {
  const std::string path = (work_dir() / "corrupt.json").string();
  std::ofstream(path) << R"({"version": 1, "kind": "points", "T_screen_from_capture": [[1,0,0]]})";
  testing::internal::CaptureStderr();
  EXPECT_EQ(run("calibrate check " + path), experiments::kExitInput);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("T_screen_from_capture"), std::string::npos) << err;
}

}  // namespace
}  // namespace chaserig::calibration
