// Whole `camera:` sessions through the program on rendered videos of the simulated subject's
// fingertip: the recorded path against the one rendered (in-plane RMS at most 1 mm), no frame
// lost, occlusions as n/a, a distractor that never takes the track; the raw capture and its
// replay; and bad input (wrong camera size, unreadable video, no calibration).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>

#include "acquisition/camera/raw_video.hpp"
#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "rendered_session.hpp"
#include "tests/experiments/test_support.hpp"
#include "user_calibration.hpp"

namespace chaserig::acquisition {
namespace {

namespace fs = std::filesystem;
using camera_test::Disc;

constexpr double kFps = 60.0;

bool hidden(std::size_t frame) { return (frame >= 200 && frame < 230) || frame == 400; }

// Rendered once per test process (ctest runs each test in one), in a folder of its own that
// goes when the process ends.
struct Fixture {
  testing_support::TempDir dir{"camera_session"};
  camera_test::RenderedSession session;
  Fixture() {
    auto scene = camera_test::default_scene();
    scene.fixed.push_back(Disc{{0.03, 0.27}, 0.028});  // a bright thing in a corner
    session = camera_test::render_session(dir.path(), scene, 5, 10.0, hidden);
  }
};

const camera_test::RenderedSession& rendered() {
  static const Fixture fixture;
  return fixture.session;
}

experiments::RunRequest camera_run(const std::string& session) {
  const auto& r = rendered();
  experiments::RunRequest req;
  req.device_uri = "camera:" + r.video.string() + "?camera=" + r.camera.string();
  req.dataset = r.dir / "runs";
  req.session = session;
  req.display_file = r.display;
  req.calibration_file = r.calibration;
  return req;
}

TEST(CameraSession, RecoversTheRenderedFingertipWithinAMillimetre) {
  const auto& r = rendered();
  const auto result = experiments::run_session(camera_run("blob"));
  EXPECT_EQ(result.exit_code, 0) << result.stop_reason;
  const auto rec = read_motion(result.paths.motion_tsv());
  ASSERT_EQ(rec.finger_m.size(), r.truth.size()) << "every frame gives one sample";
  EXPECT_EQ(result.totals.dropped, 0u);
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    EXPECT_NEAR(rec.latency_s[k], static_cast<double>(k) / kFps, 1e-6);
    if (hidden(k)) {
      EXPECT_FALSE(rec.valid[k]) << "frame " << k << " is occluded: no sample may be made up";
    } else if (rec.valid[k]) {
      EXPECT_NEAR(rec.finger_m[k][2], 0.02, 1e-9);
    }
  }
  const auto errors = camera_test::track_errors(rec, r.truth, 2);
  const std::size_t visible = r.truth.size() - 31;
  EXPECT_GE(static_cast<double>(errors.valid), 0.99 * static_cast<double>(visible));
  EXPECT_LE(errors.rms_m, 1e-3);
  EXPECT_LT(errors.max_m, 3e-3) << "the distractor took the track";
  const auto facts = read_json_file(result.paths.events_json())["ChaseRig"]["Device"];
  EXPECT_EQ(facts["FrameTimes"], "file (the video's own frame times)");
  EXPECT_EQ(facts["Frames"], r.truth.size());
}

// The whole chain a lab goes through: the camera calibrated from its own views of a printed
// board, its pose from the on-screen pattern, then the fingertip: still within a millimetre.
TEST(CameraSession, ThroughAUsersOwnCalibrationStaysWithinAMillimetre) {
  const auto& r = rendered();
  const auto user =
      camera_test::calibrate_from_views(r.dir / "user", camera_test::default_scene(), 3);
  EXPECT_LT(user.screen_rms_mm, 0.5);
  auto req = camera_run("usercalib");
  req.device_uri = "camera:" + r.video.string() + "?camera=" + user.camera.string();
  req.calibration_file = user.calibration;
  const auto result = experiments::run_session(req);
  const auto rec = read_motion(result.paths.motion_tsv());
  ASSERT_EQ(rec.finger_m.size(), r.truth.size());
  EXPECT_LE(camera_test::track_errors(rec, r.truth, 2).rms_m, 1e-3);
}

TEST(CameraSession, KeepsTheVideoAndItsReplayGivesTheSameFiles) {
  const auto live = experiments::run_session(camera_run("kept"));
  const fs::path raw = live.paths.raw_capture("avi");
  ASSERT_TRUE(fs::exists(raw)) << raw;
  ASSERT_TRUE(camera::is_raw_video(raw));
  EXPECT_EQ(camera::read_raw_video(raw).table.times_ns.size(), rendered().truth.size());
  experiments::RunRequest replay;
  replay.device_uri = "replay:" + raw.string();
  replay.dataset = rendered().dir / "runs";
  replay.session = "replayed";
  replay.calibration_file = rendered().calibration;
  replay.seed = 77;  // the session's own schedule, not a new one
  const auto again = experiments::run_session(replay);
  EXPECT_FALSE(fs::exists(again.paths.raw_capture("avi")));
  EXPECT_EQ(read_text_file(live.paths.motion_tsv()), read_text_file(again.paths.motion_tsv()));
  EXPECT_EQ(read_text_file(live.paths.events_tsv()), read_text_file(again.paths.events_tsv()));
  // Re-tracking the capture with another search runs the same frames again.
  auto retrack = camera_run("retracked");
  retrack.device_uri = "camera:" + raw.string() + "?window=off";
  const auto third = experiments::run_session(retrack);
  EXPECT_EQ(read_motion(third.paths.motion_tsv()).finger_m.size(), rendered().truth.size());
}

// `chaserig retrack`: a session's raw video through other options, into a new session beside it
// with the session's own targets and calibration; a session without a video to re-track is named.
TEST(CameraSession, RetrackWritesANewSessionFromTheRawVideo) {
  const auto& r = rendered();
  const auto live = experiments::run_session(camera_run("toretrack"));
  const std::string exe = CHASERIG_EXE;
  auto out = testing_support::run_command(exe + " retrack " + live.paths.session_dir().string() +
                                          " --set threshold=120 --set window=off");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto again = live.paths.dataset / "sub-01" / "ses-toretrackretrack1";
  ASSERT_TRUE(fs::exists(again)) << out.output;
  SessionPaths p = live.paths;
  p.session = "toretrackretrack1";
  EXPECT_EQ(read_motion(p.motion_tsv()).finger_m.size(), r.truth.size());
  EXPECT_EQ(read_text_file(live.paths.events_tsv()), read_text_file(p.events_tsv()));
  const auto device = read_json_file(p.events_json())["ChaseRig"]["Device"];
  EXPECT_NE(device["URI"].get<std::string>().find("threshold=120"), std::string::npos);
  const auto calib = read_json_file(p.events_json())["ChaseRig"]["Calibration"];
  EXPECT_EQ(calib["Kind"], "screen");
  out = testing_support::run_command(exe + " retrack " +
                                     (r.dir / "sim" / "sub-01" / "ses-01").string());
  EXPECT_EQ(out.exit_code, 3) << out.output;
  EXPECT_NE(out.output.find("no raw capture to re-track"), std::string::npos) << out.output;
}

TEST(CameraSession, RefusesACameraFileOfAnotherSize) {
  const auto& r = rendered();
  auto model = calibration::read_camera(r.camera.string());
  model.width = 1280;
  model.height = 720;
  const fs::path wrong = r.dir / "camera_720p.json";
  calibration::write_camera(wrong.string(), model);
  auto req = camera_run("wrongsize");
  req.device_uri = "camera:" + r.video.string() + "?camera=" + wrong.string();
  try {
    experiments::run_session(req);
    FAIL() << "a camera file of another size was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("640x480"), std::string::npos) << what;
    EXPECT_NE(what.find("1280x720"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(r.dir / "runs" / "sub-01" / "ses-wrongsize"));
}

TEST(CameraSession, NamesAnUnreadableOrMissingVideo) {
  const auto& r = rendered();
  const fs::path text = r.dir / "not_a_video.avi";
  std::ofstream(text) << "hello\n";
  for (const auto& [path, says] : std::vector<std::pair<fs::path, std::string>>{
           {text, "cannot read it as a video"}, {r.dir / "gone.avi", "no such video file"}}) {
    auto req = camera_run("bad");
    req.device_uri = "camera:" + path.string() + "?camera=" + r.camera.string();
    try {
      experiments::run_session(req);
      FAIL() << path;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos);
    }
  }
  auto uncalibrated = camera_run("nocalib");
  uncalibrated.calibration_file.reset();
  try {
    experiments::run_session(uncalibrated);
    FAIL() << "a camera run without a calibration was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--calibration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chaserig::acquisition
