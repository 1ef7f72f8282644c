// `chaserig run --protocol`: a study session, block by block. Each task block is one run of the
// session (run_session), breaks wait for the subject, the dataset's bookkeeping is kept, and
// `--resume` continues the subject's latest session where it stopped.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiments/presenter_choice.hpp"
#include "experiments/session_runner.hpp"
#include "experiments/study_dataset.hpp"
#include "stimulus/window_presenter.hpp"

namespace chaserig::experiments {

struct StudyRequest {
  std::filesystem::path protocol;
  std::filesystem::path dataset;
  std::string subject;
  std::optional<std::string> session;  // unset: the next free label (resume: the latest)
  bool realtime = false;
  bool resume = false;
  Participant participant;  // from flags; what is missing is asked on a terminal
  PresenterChoice presenter = PresenterChoice::Headless;
  std::optional<int> monitor;
  stimulus::WindowPresenterOptions window;  // colours, photodiode, feedback, intro
};

struct StudyResult {
  std::string session;
  std::vector<RunResult> runs;  // recorded now, in order
  bool complete = false;        // every task block has a finished run
  std::string stop_reason;
  int exit_code = 0;
};

// Throws InputError / OutputError / std::invalid_argument with one clear message before anything
// is recorded (bad protocol, existing session, nothing to resume). Progress goes to `console`
// (stderr: in place when it is a terminal); the summary to `out`.
StudyResult run_study(const StudyRequest& request, std::ostream& out, std::ostream& console,
                      bool console_is_terminal);

}  // namespace chaserig::experiments
