// `chaserig run` with the window presenter under Xvfb, end to end: frame numbers in the events,
// frame facts and the measured refresh rate in _events.json, nothing new in _motion.json; and
// the presenter choice when there is no display.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "stimulus/gl_window.hpp"
#include "tests/stimulus/xvfb_display.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;

[[maybe_unused]] ::testing::Environment* const kXvfb =
    ::testing::AddGlobalTestEnvironment(new chaserig::testing::XvfbDisplay);

fs::path fresh_dataset(const std::string& name) {
  const fs::path p = fs::path(CHASERIG_BINARY_DIR) / "tests-tmp" / name;
  fs::remove_all(p);
  return p;
}

RunRequest window_request(const fs::path& dataset) {
  RunRequest r;
  r.device_uri = "sim:?rate=120";
  r.dataset = dataset;
  r.presenter = PresenterChoice::Window;
  r.duration_s = 1.0;
  r.schedule.min_interval_s = 0.1;
  r.schedule.max_interval_s = 0.2;
  r.schedule.margin_m = 0.02;
  r.window.intro = false;
  return r;
}

TEST(WindowRun, EventsCarryFramesAndTheSidecarTheFrameFacts) {
  const RunRequest r = window_request(fresh_dataset("window-run"));
  const RunResult result = run_session(r);
  EXPECT_EQ(result.presenter, "window");
  EXPECT_EQ(result.stop_reason, "duration reached");
  const auto events = acquisition::read_events(result.paths.events_tsv());
  ASSERT_GE(events.size(), 4u);
  for (std::size_t k = 0; k < events.size(); ++k) {
    ASSERT_TRUE(events[k].frame) << "event " << k;
    EXPECT_EQ(events[k].index, static_cast<int>(k));
    if (k > 0) {
      EXPECT_GT(*events[k].frame, *events[k - 1].frame);
      EXPECT_GT(events[k].onset_s, events[k - 1].onset_s);
    }
  }
  const auto sidecar = acquisition::read_json_file(result.paths.events_json());
  EXPECT_GT(sidecar["StimulusPresentation"]["ScreenRefreshRate"].get<double>(), 0.0);
  const auto& rig = sidecar["ChaseRig"];
  EXPECT_EQ(rig["Presenter"], "window");
  EXPECT_TRUE(rig["StimulusDroppedFrames"].is_number_integer());
  EXPECT_GT(rig["StimulusFrames"].get<int>(), 10);
  const auto motion = acquisition::read_json_file(result.paths.motion_json());
  EXPECT_FALSE(motion.contains("StimulusDroppedFrames"));
  EXPECT_FALSE(motion.contains("ScreenRefreshRate"));
  ASSERT_TRUE(result.frame_log);
  EXPECT_TRUE(fs::exists(*result.frame_log));
}

// A capture frame placed as a tracker would be, and its calibration (capture -> screen).
constexpr const char* kTrackerFrame =
    "frame_x_mm=300&frame_y_mm=-200&frame_z_mm=700&frame_rz_deg=35";

fs::path tracker_calibration(const fs::path& dir) {
  calibration::CalibrationFile c;
  c.kind = "points";
  const double a = 35.0 * M_PI / 180.0;
  c.T_screen_from_capture << std::cos(a), -std::sin(a), 0, 0.3, std::sin(a), std::cos(a), 0, -0.2,
      0, 0, 1, 0.7, 0, 0, 0, 1;
  c.rms_mm = 0.5;
  c.residuals_mm = {0.5, 0.5, 0.5};
  c.created = calibration::utc_now_iso8601();
  c.device = "test";
  fs::create_directories(dir);
  const fs::path file = dir / "tracker_calib.json";
  calibration::write_calibration(file.string(), c);
  return file;
}

std::array<double, 3> mean_position(const acquisition::MotionRecording& rec) {
  std::array<double, 3> sum{};
  int n = 0;
  for (std::size_t i = 0; i < rec.valid.size(); ++i) {
    if (!rec.valid[i]) continue;
    for (int k = 0; k < 3; ++k) sum[k] += rec.finger_m[i][k];
    ++n;
  }
  for (double& v : sum) v /= std::max(n, 1);
  return sum;
}

TEST(WindowRun, AppliesItsCalibrationAsTheHeadlessRunDoes) {
  const fs::path dataset = fresh_dataset("window-calibrated");
  const fs::path files = dataset.parent_path() / "window-calibrated-files";
  const fs::path calib = tracker_calibration(files);
  // Both runs on one display geometry, so they show the same schedule of targets.
  const fs::path display = files / "display.json";
  std::ofstream(display) << R"({"width_px": 1280, "height_px": 720, "width_m": 0.64, )"
                         << R"("height_m": 0.36})";
  RunRequest window = window_request(dataset);
  window.display_file = display;
  window.device_uri = std::string("sim:?rate=120&") + kTrackerFrame;
  window.calibration_file = calib;
  window.duration_s = 3.0;
  window.session = "window";
  window.seed = 5;
  RunRequest headless = window;
  headless.presenter = PresenterChoice::Headless;
  headless.device_uri = "sim:?rate=120";
  headless.calibration_file.reset();
  headless.session = "headless";
  const auto w = acquisition::read_motion(run_session(window).paths.motion_tsv());
  const auto h = acquisition::read_motion(run_session(headless).paths.motion_tsv());
  EXPECT_EQ(w.position_frame, acquisition::PositionFrame::Screen);
  // The window run is real time, so compare the same subject's statistics, not sample by sample.
  const auto mw = mean_position(w), mh = mean_position(h);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mw[k], mh[k], 0.006) << "axis " << k;
  for (std::size_t i = 0; i < w.valid.size(); ++i) {
    if (!w.valid[i]) continue;
    ASSERT_GT(w.finger_m[i][0], -0.05) << i;
    ASSERT_LT(w.finger_m[i][0], 0.69) << i;
    ASSERT_GT(w.finger_m[i][1], -0.05) << i;
    ASSERT_LT(w.finger_m[i][1], 0.41) << i;
    ASSERT_NEAR(w.finger_m[i][2], mh[2], 0.05) << i;  // goals scatter in depth too
  }
}

TEST(WindowRun, CtrlCDuringTheIntroEndsTheRunWithItsFilesKept) {
  const fs::path dataset = fresh_dataset("window-intro-signal");
  RunRequest r = window_request(dataset);
  r.window.intro = true;  // waits for Space, which never comes
  r.duration_s = 60.0;
  const acquisition::SessionPaths paths{dataset, r.subject, r.session, "sim"};
  // The operator's Ctrl-C, once the run is waiting on its instruction screen.
  std::thread operator_hand([&] {
    for (int i = 0; i < 3000 && !fs::exists(paths.events_json()); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::raise(SIGINT);
  });
  const RunResult result = run_session(r);
  operator_hand.join();
  EXPECT_EQ(result.stop_reason, "interrupted by signal before the first target");
  const auto sidecar = acquisition::read_json_file(result.paths.events_json());
  EXPECT_EQ(sidecar["ChaseRig"]["StopReason"], "interrupted by signal before the first target");
}

TEST(WindowRun, NoDisplayFailsForWindowAndFallsBackForAuto) {
  const std::string display = std::getenv("DISPLAY");
  unsetenv("DISPLAY");
  RunRequest r = window_request(fresh_dataset("no-display"));
  try {
    run_session(r);
    ADD_FAILURE() << "a window without a display must fail";
  } catch (const stimulus::DisplayUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("--presenter headless"), std::string::npos) << e.what();
  }
  r.presenter = PresenterChoice::Auto;
  const RunResult result = run_session(r);
  setenv("DISPLAY", display.c_str(), 1);
  EXPECT_EQ(result.presenter, "headless");
  EXPECT_FALSE(result.frame_log);
}

TEST(WindowRun, ManualScheduleNeedsTheWindow) {
  RunRequest r = window_request(fresh_dataset("manual-headless"));
  r.presenter = PresenterChoice::Headless;
  r.window.manual = true;
  EXPECT_THROW(run_session(r), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::experiments
