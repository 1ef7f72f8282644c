// The board and calibrate commands end to end, in-process: files in (PNG, PDF, JSON), files out,
// exit codes and errors as the operator sees them.
#include <gtest/gtest.h>
#include <png.h>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "calibration/calibration_file.hpp"
#include "calibration/camera_model.hpp"
#include "calibration/layout_json.hpp"
#include "experiments/commands.hpp"
#include "experiments/paper_fit.hpp"
#include "synthetic_camera.hpp"
#include "tests/temp_dir.hpp"

namespace chaserig::calibration {
namespace {
namespace fs = std::filesystem;

// One per process: ctest runs these tests as parallel processes, which must not rewrite each
// other's scene files while one reads them. Removed when the process exits.
const fs::path& work_dir() {
  static const testing_support::TempDir dir("calibrate_command_test");
  return dir.path();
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

// Pixels per metre from the PNG's pHYs chunk, read back through libpng; 0 when absent.
png_uint_32 png_pixels_per_metre(const fs::path& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return 0;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_uint_32 x = 0, y = 0;
  int unit = -1;
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file);
    png_read_info(png, info);
    png_get_pHYs(png, info, &x, &y, &unit);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return x == y && unit == PNG_RESOLUTION_METER ? x : 0;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BoardCommand, WritesAPrintableBoardAndItsLayout) {
  const fs::path png = work_dir() / "board.png";
  testing::internal::CaptureStdout();
  ASSERT_EQ(run("board --rows 3 --cols 4 --tag-mm 40 --dpi 100 --out " + png.string()), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  const PatternLayout layout = read_layout((work_dir() / "board.json").string());
  ASSERT_EQ(layout.tags.size(), 12u);
  EXPECT_EQ(layout.tags[0].id, 300);  // above the on-screen pattern's ids
  EXPECT_EQ(image.cols, layout.display.width_px);
  const auto& c = layout.tags[0].corners_m;
  EXPECT_NEAR(c[1][0] - c[0][0], 0.040, 1e-12);  // tags are exactly tag-mm in board metres
  EXPECT_NEAR(c[3][1] - c[0][1], 0.040, 1e-12);
  // 100 dpi rounds to 20 px modules: 160 px per 40 mm tag, 4000 px per metre (101.6 dpi).
  EXPECT_EQ(png_pixels_per_metre(png), 4000u);
  EXPECT_NE(out.find("at 101.6 dpi"), std::string::npos) << out;
  EXPECT_NE(out.find("paper: fits A4 (210 x 297 mm) landscape; fits Letter"), std::string::npos)
      << out;

  // The PDF's page is the sheet's physical size in points, so 100 % prints true size.
  const std::string pdf = read_text(work_dir() / "board.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
  std::ostringstream media_box;
  media_box << std::fixed << std::setprecision(4) << "/MediaBox [0 0 "
            << layout.display.width_m / 0.0254 * 72 << " " << layout.display.height_m / 0.0254 * 72
            << "]";
  EXPECT_NE(pdf.find(media_box.str()), std::string::npos) << media_box.str();
  EXPECT_NE(pdf.find("/Width " + std::to_string(image.cols) + " "), std::string::npos);
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");

  // The label is drawn under the grid (dark pixels below the last tag row), none among the tags.
  const double last_row_bottom_px = layout.tags.back().corners_px[0][1];
  cv::Mat below = image.rowRange(static_cast<int>(last_row_bottom_px) + 30, image.rows);
  EXPECT_LT(cv::countNonZero(below > 128), below.total());

  EXPECT_EQ(run("board --rows 0 --cols 4 --tag-mm 40 --out " + png.string()),
            experiments::kExitUsage);
}

TEST(BoardCommand, SaysWhenTheSheetFitsNeitherA4NorLetter) {
  testing::internal::CaptureStdout();
  ASSERT_EQ(run("board --rows 2 --cols 2 --tag-mm 120 --dpi 30 --out " +
                (work_dir() / "big.png").string()),
            0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("does not fit A4 (210 x 297 mm) in either orientation; does not fit Letter "
                     "(215.9 x 279.4 mm) in either orientation"),
            std::string::npos)
      << out;
  EXPECT_EQ(experiments::paper_fit(250, 200),
            "fits A4 (210 x 297 mm) landscape; fits Letter "
            "(215.9 x 279.4 mm) landscape");
  EXPECT_EQ(experiments::paper_fit(213, 285),
            "does not fit A4 (210 x 297 mm) in either "
            "orientation; does not fit Letter (215.9 x 279.4 "
            "mm) in either orientation");
  EXPECT_EQ(experiments::paper_fit(200, 290),
            "fits A4 (210 x 297 mm) portrait; does not fit "
            "Letter (215.9 x 279.4 mm) in either orientation");
}

TEST(BoardCommand, RefusesIdsThePatternUses) {
  const std::string png = (work_dir() / "low.png").string();
  fs::remove(png);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run("board --rows 3 --cols 4 --tag-mm 40 --first-id 290 --out " + png),
            experiments::kExitUsage);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("board ids 290-301 overlap the on-screen pattern's tag36h11 ids 0-299"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(png));
  // Another family cannot be confused with the pattern, and the range above it is free.
  EXPECT_EQ(
      run("board --rows 3 --cols 4 --tag-mm 40 --gap-mm 12 --family tag25h9 --first-id 0 --out " +
          png),
      0);
  EXPECT_EQ(run("board --rows 3 --cols 4 --tag-mm 40 --first-id 575 --out " + png), 0);
}

// Issue #12's new user, end to end: board photos in, a CAMERA_JSON out with k3 held at 0, every
// parameter's standard deviation, the coverage of the image and the warnings.
TEST(CalibrateCamera, WritesStandardDeviationsCoverageAndWarnings) {
  const fs::path dir = work_dir() / "camera_views";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path png = work_dir() / "cam_board.png";
  ASSERT_EQ(run("board --rows 4 --cols 5 --tag-mm 30 --dpi 150 --out " + png.string()), 0);
  const std::string board = (work_dir() / "cam_board.json").string();
  const PatternLayout layout = read_layout(board);
  const cv::Mat texture = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);  // label and all
  CameraModel truth;
  truth.width = 640;
  truth.height = 480;
  truth.K = cv::Matx33d(540, 0, 319.5, 0, 540, 239.5, 0, 0, 1);
  const synthetic::RayGrid grid(truth, 2);
  const Eigen::Vector3d centre(layout.display.width_m / 2, layout.display.height_m / 2, 0.0);
  const Eigen::Vector3d offsets[] = {{0, 0, 0.45},    {0.12, 0, 0.42},     {-0.12, 0.02, 0.42},
                                     {0, 0.12, 0.42}, {0.02, -0.12, 0.42}, {0.1, 0.1, 0.44}};
  unsigned seed = 1;
  for (const auto& offset : offsets) {
    synthetic::RenderOptions render;
    render.seed = seed;
    const cv::Mat view = synthetic::render_view(
        grid, layout, texture, synthetic::look_at(centre + offset, centre).inverse(), render);
    cv::imwrite((dir / ("view" + std::to_string(seed++) + ".png")).string(), view);
  }
  const std::string camera_json = (work_dir() / "cam.json").string();
  testing::internal::CaptureStderr();
  ASSERT_EQ(run("calibrate camera --board " + board + " --images " + dir.string() + " --out " +
                camera_json),
            0);
  const std::string err = testing::internal::GetCapturedStderr();
  const nlohmann::json j = nlohmann::json::parse(read_text(camera_json));
  EXPECT_EQ(j["dist"][4], 0.0);
  EXPECT_EQ(j["k3_fixed"], true);
  for (const char* name : {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"}) {
    EXPECT_GT(j["std"][name].get<double>(), 0.0) << name;
  }
  EXPECT_EQ(j["std"]["k3"], 0.0);
  EXPECT_EQ(j["coverage"]["grid"], nlohmann::json({3, 3}));
  EXPECT_EQ(j["coverage"]["corners"].size(), 3u);
  ASSERT_TRUE(j["warnings"].is_array());
  for (const auto& w : j["warnings"]) {
    EXPECT_NE(err.find("warning: " + w.get<std::string>()), std::string::npos) << err;
  }
  const CameraModel fitted = read_camera(camera_json);
  EXPECT_NEAR(fitted.K(0, 0), 540, 5.4);

  const std::string free_json = (work_dir() / "cam_k3.json").string();
  ASSERT_EQ(run("calibrate camera --k3 --board " + board + " --images " + dir.string() + " --out " +
                free_json),
            0);
  const nlohmann::json free_k3 = nlohmann::json::parse(read_text(free_json));
  EXPECT_EQ(free_k3["k3_fixed"], false);
  EXPECT_GT(free_k3["std"]["k3"].get<double>(), 0.0);

  // What each file does to the screen pose: the on-screen pattern seen from 0.9 m.
  const DisplayGeometry display{1920, 1080, 0.8856, 0.4982};
  const TagFamily family("tag36h11");
  const PatternLayout screen = layout_grid(display, family, fill_grid(display, family, 5, 8, 40));
  write_layout((work_dir() / "cam_layout.json").string(), screen);
  const Eigen::Vector3d middle(0.44, 0.25, 0.0);
  cv::imwrite(
      (work_dir() / "cam_screen.png").string(),
      synthetic::render_view(
          grid, screen, render_layout(screen),
          synthetic::look_at(middle + Eigen::Vector3d(0.1, 0.05, 0.9), middle).inverse(), {}));
  const std::string truth_json = (work_dir() / "cam_truth.json").string();
  write_camera(truth_json, truth);
  double rms_mm[3] = {0, 0, 0};
  const std::string files[3] = {camera_json, free_json, truth_json};
  for (int i = 0; i < 3; ++i) {
    const std::string calib = (work_dir() / "cam_calib.json").string();
    ASSERT_EQ(run("calibrate screen --camera " + files[i] + " --layout " +
                  (work_dir() / "cam_layout.json").string() + " --images " +
                  (work_dir() / "cam_screen.png").string() + " --max-rms-mm 100 --out " + calib),
              0);
    rms_mm[i] = read_calibration(calib).rms_mm;
  }
  std::printf("screen pose rms: k3 fixed %.3f mm, k3 free %.3f mm, true camera %.3f mm\n",
              rms_mm[0], rms_mm[1], rms_mm[2]);
  EXPECT_LT(rms_mm[0], rms_mm[1]);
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

// A printed board (ids from 300) in view beside the screen is set aside with a note; the pose is
// the screen's alone.
TEST(CalibrateScreen, IgnoresABoardsTagsInView) {
  const fs::path dir = work_dir();
  const ScreenScene& scene = write_screen_scene(dir);
  PatternLayout board = scene.layout;
  for (auto& tag : board.tags) tag.id += 300;
  const synthetic::RayGrid grid(scene.camera, 2);
  cv::imwrite((dir / "board_in_view.png").string(),
              synthetic::render_view(grid, board, render_layout(board),
                                     scene.T_screen_from_camera.inverse(), {}));
  const std::string calib = (dir / "board_calib.json").string();
  testing::internal::CaptureStderr();
  ASSERT_EQ(run("calibrate screen --camera " + (dir / "camera.json").string() + " --layout " +
                (dir / "layout.json").string() + " --images " + (dir / "screen.png").string() +
                " " + (dir / "board_in_view.png").string() + " --out " + calib),
            0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("ignored tags 300 301"), std::string::npos) << err;
  EXPECT_NE(err.find("are a printed board's"), std::string::npos) << err;
  const CalibrationFile file = read_calibration(calib);
  EXPECT_EQ(file.residuals_mm.size(), 4 * scene.layout.tags.size());
  EXPECT_LT(file.rms_mm, 1.0);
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
