// The experiment loop behind `chaserig run` and `chaserig demo`: one presenter, one source and
// one session writer stepped together on the rig clock until the session ends.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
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

// A study's block recorded as one run of its session.
struct BlockRun {
  int run = 1;               // the BIDS run index (`_run-N`)
  int index = 0;             // the block's place in the protocol, from 0
  std::string name;          // the events' block column
  bool practice = false;     // recorded, marked not for analysis
  std::string instructions;  // the presenter's instruction screen (empty: its own)
  std::string protocol;      // the protocol file, for the sidecar
};

// What the experiment loop tells whoever watches it (the study's operator console), every
// fifth of a second of the rig clock, and what it may be told back.
struct RunProgress {
  double elapsed_s = 0.0;
  std::optional<double> end_s;  // when the run ends by itself (duration, last target)
  std::uint64_t samples = 0, invalid = 0, dropped = 0;
  double nominal_rate_hz = 0.0;
  double tracking_lost_s = 0.0;  // how long the fingertip has been untracked now (0: tracked)
};
enum class RunCommand { Continue, Abort /* end the block */, Pause, Quit /* end the study */ };
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual RunCommand progress(const RunProgress& p) = 0;
  // After the run's files are closed, while its presenter is still up (a break message on it).
  virtual void after_run(stimulus::Presenter& presenter) = 0;
};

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
  std::optional<BlockRun> block;            // a study's block: a run of the session
  // A study's window, open from block to block: a window in it is presented on (none, or one
  // the operator closed: a new one opens), and the run leaves its window there when it ends.
  std::unique_ptr<stimulus::GlWindow>* kept_window = nullptr;
  RunObserver* observer = nullptr;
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
  int exit_code = 0;                          // non-zero when the device failed
  RunCommand command = RunCommand::Continue;  // what the observer said last (Abort, Pause, Quit)
};

inline constexpr double kDefaultDuration_s = 60.0;

// Throws std::runtime_error / std::invalid_argument with a clear message before recording starts
// (bad device, display, existing session); once recording, device faults end the session cleanly.
RunResult run_session(const RunRequest& request);

void print_run_summary(const RunResult& result, std::ostream& out);

}  // namespace chaserig::experiments
