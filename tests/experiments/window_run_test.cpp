// `chaserig run` with the window presenter under Xvfb, end to end: frame numbers in the events,
// frame facts and the measured refresh rate in _events.json, nothing new in _motion.json; and
// the presenter choice when there is no display.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;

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
  const auto sidecar = read_json_file(result.paths.events_json());
  EXPECT_GT(sidecar["StimulusPresentation"]["ScreenRefreshRate"].get<double>(), 0.0);
  const auto& rig = sidecar["ChaseRig"];
  EXPECT_EQ(rig["Presenter"], "window");
  EXPECT_TRUE(rig["StimulusDroppedFrames"].is_number_integer());
  EXPECT_GT(rig["StimulusFrames"].get<int>(), 10);
  const auto motion = read_json_file(result.paths.motion_json());
  EXPECT_FALSE(motion.contains("StimulusDroppedFrames"));
  EXPECT_FALSE(motion.contains("ScreenRefreshRate"));
  ASSERT_TRUE(result.frame_log);
  EXPECT_TRUE(fs::exists(*result.frame_log));
}

// A study's blocks share one window: the second run presents on the first run's window, which
// stays open between them, and still stamps its own frames.
TEST(WindowRun, AKeptWindowIsPresentedOnByTheNextRun) {
  std::unique_ptr<stimulus::GlWindow> kept;
  RunRequest r = window_request(fresh_dataset("window-kept"));
  r.kept_window = &kept;
  const RunResult first = run_session(r);
  ASSERT_TRUE(kept);
  const stimulus::GlWindow* window = kept.get();
  r.session = "02";
  const RunResult second = run_session(r);
  EXPECT_EQ(second.presenter, "window");
  EXPECT_EQ(second.stop_reason, "duration reached");
  EXPECT_EQ(kept.get(), window);
  const auto events = acquisition::read_events(second.paths.events_tsv());
  ASSERT_GE(events.size(), 4u);
  for (std::size_t k = 1; k < events.size(); ++k) {
    ASSERT_TRUE(events[k].frame && events[k - 1].frame) << "event " << k;
    EXPECT_GT(*events[k].frame, *events[k - 1].frame);
  }
  EXPECT_GT(read_json_file(second.paths.events_json())["ChaseRig"]["StimulusFrames"].get<int>(),
            10);
  // Without a place to keep it, a run's window closes with the run.
  r.session = "03";
  r.kept_window = nullptr;
  run_session(r);
  EXPECT_EQ(kept.get(), window);
}

TEST(WindowRun, FullscreenRunSaysWhereItsDisplaySizeCameFromAndDoubtsXvfbs) {
  RunRequest r = window_request(fresh_dataset("window-fullscreen"));
  r.monitor = 0;
  r.duration_s = 0.3;
  ::testing::internal::CaptureStderr();
  const RunResult result = run_session(r);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("display   0.508 x 0.285 m, 1920 x 1080 px (0.265 mm/px), from the "
                     "monitor's own report"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("warning   display size: the monitor's size is exactly 96 dpi"),
            std::string::npos)
      << err;
  const auto rig = read_json_file(result.paths.events_json())["ChaseRig"];
  EXPECT_EQ(rig["Fullscreen"], true);
  EXPECT_EQ(rig["Display"]["width_px"], 1920);
  EXPECT_EQ(rig["Display"]["height_px"], 1080);
  const auto& size = rig["DisplaySize"];
  EXPECT_NE(size["Source"].get<std::string>().find("EDID"), std::string::npos) << size;
  ASSERT_EQ(size["Warnings"].size(), 1u) << size;
  EXPECT_NE(size["Warnings"][0].get<std::string>().find("Xvfb"), std::string::npos) << size;
  EXPECT_NEAR(rig["Text"]["CapHeight_px"].get<double>(), 10.0 / (285.0 / 1080), 1e-9);
}

TEST(WindowRun, ADisplayFileIsNamedAsTheSizesSource) {
  const fs::path dataset = fresh_dataset("window-display-file");
  fs::create_directories(dataset.parent_path());
  const fs::path display = dataset.parent_path() / "window-display-file.json";
  std::ofstream(display) << R"({"width_px": 1280, "height_px": 720, "width_m": 0.64, )"
                         << R"("height_m": 0.36})";
  RunRequest r = window_request(dataset);
  r.display_file = display;
  r.duration_s = 0.3;
  ::testing::internal::CaptureStderr();
  const RunResult result = run_session(r);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("from the display file " + display.string()), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  const auto rig = read_json_file(result.paths.events_json())["ChaseRig"];
  EXPECT_EQ(rig["DisplaySize"]["Source"], "the display file " + display.string());
  EXPECT_EQ(rig["Fullscreen"], false);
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

// Where the hand rests at the end of each target's hold: the median of its last 100 ms.
std::vector<std::array<double, 3>> settled_positions(
    const acquisition::MotionRecording& rec, const std::vector<acquisition::TargetEvent>& e) {
  std::vector<std::array<double, 3>> out;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    const double end = e[k + 1].onset_s;
    std::array<std::vector<double>, 3> axis;
    for (std::size_t i = 0; i < rec.valid.size(); ++i) {
      if (!rec.valid[i] || rec.latency_s[i] < end - 0.1 || rec.latency_s[i] >= end) continue;
      for (int a = 0; a < 3; ++a) axis[a].push_back(rec.finger_m[i][a]);
    }
    std::array<double, 3> m{};
    for (int a = 0; a < 3; ++a) {
      if (axis[a].empty()) return {};
      std::nth_element(axis[a].begin(), axis[a].begin() + axis[a].size() / 2, axis[a].end());
      m[a] = axis[a][axis[a].size() / 2];
    }
    out.push_back(m);
  }
  return out;
}

TEST(WindowRun, AppliesItsCalibrationAsTheHeadlessRunDoes) {
  const fs::path dataset = fresh_dataset("window-calibrated");
  const fs::path files = dataset.parent_path() / "window-calibrated-files";
  const fs::path calib = tracker_calibration(files);
  // Both runs on one display geometry, so they show the same schedule of targets; a subject who
  // reaches each target exactly, so where the hand settles does not depend on frame timing.
  const fs::path display = files / "display.json";
  std::ofstream(display) << R"({"width_px": 1280, "height_px": 720, "width_m": 0.64, )"
                         << R"("height_m": 0.36})";
  const fs::path model = files / "exact.json";
  std::ofstream(model) << R"({"eps_target": {"h": 0, "c": 0, "d": 0.05}, "eps_reach": 0})";
  RunRequest window = window_request(dataset);
  window.display_file = display;
  window.device_uri = "sim:?rate=120&noise_mm=0.5&model=" + model.string() + "&" + kTrackerFrame;
  window.calibration_file = calib;
  window.duration_s = 6.0;
  window.schedule.min_interval_s = 0.9;
  window.schedule.max_interval_s = 1.1;
  window.session = "window";
  window.seed = 5;
  RunRequest headless = window;
  headless.presenter = PresenterChoice::Headless;
  headless.device_uri = "sim:?rate=120&noise_mm=0.5&model=" + model.string();
  headless.calibration_file.reset();
  headless.session = "headless";
  const RunResult wr = run_session(window);
  const RunResult hr = run_session(headless);
  const auto w = acquisition::read_motion(wr.paths.motion_tsv());
  const auto h = acquisition::read_motion(hr.paths.motion_tsv());
  EXPECT_EQ(w.position_frame, acquisition::PositionFrame::Screen);
  const auto we = acquisition::read_events(wr.paths.events_tsv());
  const auto he = acquisition::read_events(hr.paths.events_tsv());
  const auto ws = settled_positions(w, we), hs = settled_positions(h, he);
  ASSERT_GE(ws.size(), 3u);
  ASSERT_EQ(ws.size(), hs.size());
  for (std::size_t k = 0; k < ws.size(); ++k) {
    EXPECT_NEAR(we[k].x_m, he[k].x_m, 1e-9);  // the same targets
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(ws[k][a], hs[k][a], 0.006) << "target " << k;
  }
}

TEST(WindowRun, CtrlCDuringTheIntroEndsTheRunWithItsFilesKept) {
  const fs::path dataset = fresh_dataset("window-intro-signal");
  RunRequest r = window_request(dataset);
  r.window.intro = true;  // waits for Space, which never comes
  r.duration_s = 60.0;
  const acquisition::SessionPaths paths{dataset, r.subject, r.session, "sim", std::nullopt};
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
  const auto sidecar = chaserig::read_json_file(result.paths.events_json());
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
