// The experiment loop behind `chaserig run` and `chaserig demo`: one presenter, one source and
// one session writer stepped together on the rig clock until the session ends.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_writer.hpp"
#include "acquisition/sample_guard.hpp"
#include "acquisition/source.hpp"
#include "experiments/commands.hpp"
#include "experiments/presenter_choice.hpp"
#include "stimulus/schedule.hpp"
#include "stimulus/window_presenter.hpp"

namespace chaserig::experiments {

struct RunRequest {
  std::string device_uri;
  std::filesystem::path dataset;
  std::string subject = "01";
  std::string session = "01";
  std::optional<double> duration_s;  // neither: a replay runs to its end, others for 60 s
  std::optional<int> jumps;
  std::uint64_t seed = 1;
  std::optional<std::filesystem::path> display_file;
  // A CALIB_JSON: samples are recorded in the screen frame through its transform.
  std::optional<std::filesystem::path> calibration_file;
  // Or a CALIB_JSON's content, with where it came from (a re-tracked session's own).
  std::optional<nlohmann::json> calibration_json;
  std::string calibration_origin;
  stimulus::ScheduleOptions schedule;
  // A recorded schedule (and its display) shown instead of one drawn from the seed, as a replay
  // shows its own: `chaserig generate --events`. A device's own recorded schedule wins over it.
  std::optional<acquisition::RecordedStimulus> recorded_schedule;
  std::string recorded_schedule_origin;  // where it came from, for the Schedule facts
  // Merged into the session's ChaseRig facts (_events.json), e.g. what generated the session.
  nlohmann::json extra_facts = nlohmann::json::object();
  bool realtime = false;
  PresenterChoice presenter = PresenterChoice::Headless;
  std::optional<int> monitor;               // window: fullscreen on this monitor; unset: windowed
  stimulus::WindowPresenterOptions window;  // target, colours, photodiode, manual mode, intro
};

struct RunResult {
  acquisition::SessionPaths paths;
  acquisition::SessionTotals totals;
  std::string stop_reason;
  std::string presenter;                           // "window" or "headless"
  std::optional<std::filesystem::path> frame_log;  // the window's frame-interval log
  double duration_s = 0.0;
  std::optional<std::filesystem::path> truth;  // the simulator's ground truth, when there is one
  acquisition::DeviceFaults faults;
  int exit_code = 0;  // non-zero when the device failed
};

inline constexpr double kDefaultDuration_s = 60.0;

// Throws std::runtime_error / std::invalid_argument with a clear message before recording starts
// (bad device, display, existing session); once recording, device faults end the session cleanly.
RunResult run_session(const RunRequest& request);

void print_run_summary(const RunResult& result, std::ostream& out);

}  // namespace chaserig::experiments
