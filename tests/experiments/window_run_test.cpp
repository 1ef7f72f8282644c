// `chaserig run` with the window presenter under Xvfb, end to end: frame numbers in the events,
// frame facts and the measured refresh rate in _events.json, nothing new in _motion.json; and
// the presenter choice when there is no display.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"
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
