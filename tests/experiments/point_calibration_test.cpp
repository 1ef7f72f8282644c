// `chaserig calibrate points --device` through a simulated tracker placed away from the screen:
// the recovered transform, a calibrated run in the screen frame, refusals and device failures.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/point_table.hpp"
#include "experiments/session_runner.hpp"
#include "test_support.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

using testing_support::kExe;

// The tracker: 0.3 m right, 0.2 m down and 0.7 m in front of the screen's origin, turned.
constexpr double kFrameMm[3] = {300.0, -200.0, 700.0};
constexpr double kFrameDeg[3] = {20.0, -10.0, 35.0};
const std::string kFrame =
    "frame_x_mm=300&frame_y_mm=-200&frame_z_mm=700&frame_rx_deg=20&"
    "frame_ry_deg=-10&frame_rz_deg=35";

Eigen::Matrix4d true_screen_from_capture() {
  constexpr double kDeg = M_PI / 180.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(kFrameDeg[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(kFrameDeg[1] * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(kFrameDeg[0] * kDeg, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = 1e-3 * Eigen::Vector3d(kFrameMm[0], kFrameMm[1], kFrameMm[2]);
  return T;
}

// A subject who corrects any miss over 2 mm, as an operator placing the fingertip does.
fs::path careful_model(const fs::path& dir) {
  const fs::path p = dir / "careful.json";
  std::ofstream(p) << R"({"correction_threshold": 0.002})";
  return p;
}

std::string sim_uri(const fs::path& dir, const std::string& extra = "") {
  return "'sim:?hover_mm=0&model=" + careful_model(dir).string() + "&" + kFrame + extra + "'";
}

// Largest distance between where two transforms put the display's corners and centre, mm.
double worst_mapping_mm(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  double worst = 0.0;
  for (double x : {0.0, 0.4428, 0.8856}) {
    for (double y : {0.0, 0.249, 0.4981}) {
      const Eigen::Vector4d screen(x, y, 0.0, 1.0);
      const Eigen::Vector4d capture = b.inverse() * screen;
      worst = std::max(worst, 1e3 * (a * capture - screen).norm());
    }
  }
  return worst;
}

TEST(CalibratePointsLive, RecoversTheTrackersFrameAndSavesItsPoints) {
  testing_support::TempDir dir("points_live");
  const auto calib = dir.path() / "calib.json", table = dir.path() / "points.csv";
  const auto r = run_command(kExe + " calibrate points --presenter headless --seed 1 --device " +
                             sim_uri(dir.path()) + " --save-points " + table.string() + " --out " +
                             calib.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("target 9/9"), std::string::npos) << r.output;
  const auto file = calibration::read_calibration(calib.string());
  EXPECT_EQ(file.kind, "points");
  EXPECT_NE(file.device.find("sim:"), std::string::npos);
  ASSERT_EQ(file.residuals_mm.size(), 9u);
  EXPECT_LT(file.rms_mm, 3.0);
  EXPECT_LT(worst_mapping_mm(file.T_screen_from_capture, true_screen_from_capture()), 3.0);

  // The saved table gives the same registration offline.
  ASSERT_EQ(calibration::read_point_table(table.string()).size(), 9u);
  const auto again = dir.path() / "again.json";
  ASSERT_EQ(run_command(kExe + " calibrate points --points " + table.string() + " --out " +
                        again.string())
                .exit_code,
            0);
  EXPECT_LT(worst_mapping_mm(calibration::read_calibration(again.string()).T_screen_from_capture,
                             file.T_screen_from_capture),
            1e-3);
}

TEST(CalibratePointsLive, ACalibratedRunRecordsInTheScreenFrame) {
  testing_support::TempDir dir("points_run");
  const auto calib = dir.path() / "calib.json";
  ASSERT_EQ(
      run_command(kExe + " calibrate points --presenter headless --seed 1 --targets 6 --device " +
                  sim_uri(dir.path()) + " --out " + calib.string())
          .exit_code,
      0);
  // The same subject and noise seen by a tracker at the screen origin, and by the turned one.
  RunRequest plain;
  plain.device_uri = "sim:?hover_mm=0&seed=5";
  plain.dataset = dir.path() / "data";
  plain.session = "plain";
  plain.duration_s = 10.0;
  RunRequest mapped = plain;
  mapped.session = "mapped";
  mapped.device_uri = "sim:?hover_mm=0&seed=5&" + kFrame;
  mapped.calibration_file = calib;
  const auto a = acquisition::read_motion(run_session(plain).paths.motion_tsv());
  const auto b = acquisition::read_motion(run_session(mapped).paths.motion_tsv());
  ASSERT_EQ(a.latency_s.size(), b.latency_s.size());
  double worst_mm = 0.0;
  for (std::size_t i = 0; i < a.latency_s.size(); ++i) {
    if (!a.valid[i]) continue;
    for (int k = 0; k < 3; ++k) {
      // Noise is added in each tracker's own axes, so compare within a few noise widths.
      worst_mm = std::max(worst_mm, 1e3 * std::abs(b.finger_m[i][k] - a.finger_m[i][k]));
    }
  }
  EXPECT_LT(worst_mm, 6.0);
}

TEST(CalibratePointsLive, RefusesACarelessSubjectButKeepsThePoints) {
  testing_support::TempDir dir("points_careless");
  const auto calib = dir.path() / "calib.json", table = dir.path() / "points.csv";
  // The paper's subject settles anywhere within 1 cm of a target: too loose to calibrate with.
  const auto r =
      run_command(kExe + " calibrate points --presenter headless --seed 1 --device 'sim:?" +
                  kFrame + "' --save-points " + table.string() + " --out " + calib.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("point registration refused"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(calib));
  EXPECT_EQ(calibration::read_point_table(table.string()).size(), 9u);
}

TEST(CalibratePointsLive, SkipsTargetsNeverHeldAndFailsWithUnderThree) {
  testing_support::TempDir dir("points_lost");
  const auto r = run_command(kExe + " calibrate points --presenter headless --seed 1 --targets 4 " +
                             "--timeout-s 2 --device 'sim:?dropout=1' --out " +
                             (dir.path() / "c.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("skipped: not held still within 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("only 0 of 4 targets captured"), std::string::npos) << r.output;
}

TEST(CalibratePointsLive, OptionsAndDeviceFailuresGiveOneClearError) {
  testing_support::TempDir dir("points_bad");
  const std::string out = " --out " + (dir.path() / "c.json").string();
  auto r = run_command(kExe + " calibrate points" + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("exactly one of --points and --device"), std::string::npos);
  const auto table = dir.path() / "t.csv";
  std::ofstream(table) << "0,0,0,0,0,0\n";
  r = run_command(kExe + " calibrate points --device sim: --points " + table.string() + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_command(kExe + " calibrate points --device 'sim:?warp=1'" + out);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("unknown option 'warp'"), std::string::npos) << r.output;

  // A replayed session ends long before nine targets are held.
  ASSERT_EQ(run_command(kExe + " run --device sim: --duration 1 --subject 1 --session 1 --out " +
                        (dir.path() / "data").string())
                .exit_code,
            0);
  const auto motion =
      dir.path() / "data/sub-1/ses-1/motion/sub-1_ses-1_task-chase_tracksys-sim_motion.tsv";
  r = run_command(kExe + " calibrate points --presenter headless --seed 1 --device replay:" +
                  motion.string() + out);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("stream ended at target"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "c.json"));
}

}  // namespace
}  // namespace chaserig::experiments
