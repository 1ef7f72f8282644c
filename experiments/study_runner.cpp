// The study loop: protocol and session checked, participants and protocol copies written, then
// each block in turn (a run, or a break), and at the end the session's fit and the subject's
// model. On resume the session's runs say which blocks are done; an interrupted one is recovered.
#include "experiments/study_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_recovery.hpp"
#include "acquisition/interrupt.hpp"
#include "acquisition/registry.hpp"
#include "experiments/exit_codes.hpp"
#include "experiments/operator_console.hpp"
#include "experiments/protocol.hpp"
#include "experiments/run_seed.hpp"
#include "experiments/study_summary.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace acq = acquisition;
namespace fs = std::filesystem;

namespace {

struct RecordedRun {
  int run = 0;
  int block = -1;
  std::string stop_reason;
};

// The runs a session holds, from their _events.json; an interrupted one is recovered first
// (its samples kept, the sidecars closed) and reported as interrupted.
std::vector<RecordedRun> session_runs(const acq::SessionPaths& session, std::ostream& console) {
  std::vector<RecordedRun> runs;
  if (!fs::is_directory(session.motion_dir())) return runs;
  std::map<int, fs::path> motion_of_run;
  for (const auto& e : fs::directory_iterator(session.motion_dir())) {
    if (!acq::is_motion_tsv(e.path())) continue;
    const auto p = acq::paths_from_motion_tsv(e.path());
    if (p.run) motion_of_run[*p.run] = e.path();
  }
  for (const auto& [run, motion] : motion_of_run) {
    acq::SessionPaths p = acq::paths_from_motion_tsv(motion);
    const auto report = acq::recover_recording(p);
    if (report.state == acq::SessionState::Interrupted) {
      for (const auto& scheme : acq::builtin_schemes()) {
        if (scheme.recover) scheme.recover(p);
      }
      console << "recovered run " << run << " (interrupted): " << report.samples
              << " samples up to " << report.last_latency_s << " s kept\n";
      // Its scans.tsv row, which the run would have added once it closed.
      add_scan(p.session_dir(), "sub-" + p.subject + "_ses-" + p.session, motion,
               read_json_file(p.events_json())["ChaseRig"].value("StartedAtUnix_s", 0.0));
    }
    const nlohmann::json rig = read_json_file(p.events_json())["ChaseRig"];
    RecordedRun r;
    r.run = run;
    r.block = rig.contains("Block") ? rig["Block"].value("Index", -1) : -1;
    r.stop_reason = rig.value("StopReason", "");
    if (rig.contains("Interruption")) r.stop_reason = "interrupted";
    runs.push_back(r);
  }
  return runs;
}

std::optional<std::string> ask(const std::string& question) {
  std::cerr << question << std::flush;
  std::string answer;
  if (!std::getline(std::cin, answer) || answer.empty()) return std::nullopt;
  return answer;
}

// Flags first; what they leave open is asked on a terminal (once per subject), else n/a.
Participant complete_participant(const StudyRequest& req) {
  Participant p = req.participant;
  if (!::isatty(STDIN_FILENO) || participant_known(req.dataset, req.subject)) return p;
  while (!p.age) {
    const auto a = ask("age of sub-" + req.subject + " (years, Enter to skip): ");
    if (!a) break;
    try {
      const double v = std::stod(*a);
      if (v >= 0 && v <= 150) p.age = v;
    } catch (const std::exception&) {
    }
  }
  while (!p.sex) {
    const auto s = ask("sex (male, female, other; Enter to skip): ");
    if (!s) break;
    try {
      p.sex = sex_level(*s, "sex");
    } catch (const std::invalid_argument& e) {
      std::cerr << e.what() << "\n";
    }
  }
  while (!p.handedness) {
    const auto h = ask("handedness (left, right, ambidextrous; Enter to skip): ");
    if (!h) break;
    try {
      p.handedness = handedness_level(*h, "handedness");
    } catch (const std::invalid_argument& e) {
      std::cerr << e.what() << "\n";
    }
  }
  return p;
}

enum class BreakEnd { Advanced, Quit };

// A break: the message on the subject's screen when there is one, Space or Enter there or on
// the terminal ends it after min_s; with neither to press in, it ends by itself after min_s.
BreakEnd hold_break(const ProtocolBlock& b, stimulus::Presenter* presenter, TerminalKeys& keys,
                    std::ostream& console) {
  const bool screen = presenter && presenter->has_screen();
  console << "break " << b.name << ": " << b.message;
  if (screen || keys.available()) console << " (Space or Enter after " << b.min_s << " s)";
  console << "\n" << std::flush;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stimulus::MessageKey key =
        screen ? presenter->show_message(b.message) : stimulus::MessageKey::none;
    if (const auto k = keys.poll()) {
      if (*k == ' ' || *k == '\n' || *k == '\r') key = stimulus::MessageKey::advance;
      if (*k == 'q' || *k == 'Q' || *k == 27) key = stimulus::MessageKey::quit;
    }
    if (key == stimulus::MessageKey::quit || acq::interrupt_requested()) return BreakEnd::Quit;
    if (waited >= b.min_s) {
      if (key == stimulus::MessageKey::advance || (!screen && !keys.available())) {
        return BreakEnd::Advanced;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The end message: on the subject's screen until a key or 3 s, as a line on the console.
void show_end(const std::string& text, stimulus::Presenter& presenter, std::ostream& console) {
  console << text << "\n";
  if (!presenter.has_screen()) return;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
    if (presenter.show_message(text) != stimulus::MessageKey::none) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

RunRequest block_request(const StudyRequest& req, const Protocol& p, const std::string& session,
                         const ProtocolBlock& b, int index, int run) {
  RunRequest r;
  r.device_uri = p.device;
  r.dataset = req.dataset;
  r.subject = req.subject;
  r.session = session;
  r.duration_s = b.duration_s;
  r.jumps = b.jumps;
  if (!b.duration_s && !b.jumps) r.duration_s = kDefaultDuration_s;
  r.seed = b.seed.value_or(1);
  r.display_file = p.display;
  r.calibration_file = p.calibration;
  if (b.min_interval_s) r.schedule.min_interval_s = *b.min_interval_s;
  if (b.max_interval_s) r.schedule.max_interval_s = *b.max_interval_s;
  if (b.margin_mm) r.schedule.margin_m = *b.margin_mm / 1000.0;
  r.realtime = req.realtime;
  r.presenter = req.presenter;
  r.monitor = req.monitor;
  r.window = req.window;
  if (b.target_mm) r.window.target_diameter_mm = *b.target_mm;
  r.window.manual = b.manual;
  r.block = BlockRun{run, index, b.name, b.practice, b.instructions, p.file.string()};
  return r;
}

void add_scan_of(const RunResult& r) {
  const auto rig = read_json_file(r.paths.events_json())["ChaseRig"];
  add_scan(r.paths.session_dir(), "sub-" + r.paths.subject + "_ses-" + r.paths.session,
           r.paths.motion_tsv(), rig.value("StartedAtUnix_s", 0.0));
}

}  // namespace

StudyResult run_study(const StudyRequest& req, std::ostream& out, std::ostream& console,
                      bool console_is_terminal) {
  acq::InterruptScope interrupt_scope;
  acq::check_bids_label(req.subject, "subject");
  if (req.session) acq::check_bids_label(*req.session, "session");
  // The whole protocol is checked (keys, values, device, calibration, display) before anything.
  Protocol protocol = load_protocol(req.protocol);
  StudyResult result;
  if (req.resume) {
    const auto sessions = subject_sessions(req.dataset, req.subject);
    if (!req.session && sessions.empty()) {
      throw InputError(req.dataset.string() + ": sub-" + req.subject +
                       " has no session to resume (run without --resume to start one)");
    }
    result.session = req.session.value_or(sessions.empty() ? "" : sessions.back());
    const fs::path resolved = resolved_protocol_copy(req.dataset, req.subject, result.session);
    if (!fs::exists(resolved)) {
      throw InputError(resolved.string() + ": missing, so ses-" + result.session +
                       " was not recorded from a protocol and cannot be resumed");
    }
    const fs::path original = protocol_copy(req.dataset, req.subject, result.session);
    if (fs::exists(original) && read_text_file(original) != read_text_file(req.protocol)) {
      console << "warning: " << req.protocol.string() << " differs from the protocol ses-"
              << result.session << " started with; resuming with that one (" << resolved.string()
              << ")\n";
    }
    protocol = load_protocol(resolved);
  } else {
    result.session = req.session.value_or(next_free_session(req.dataset, req.subject));
    const fs::path dir = req.dataset / ("sub-" + req.subject) / ("ses-" + result.session);
    if (fs::exists(dir)) {
      throw OutputError(dir.string() +
                        " already exists and is never overwritten (--resume continues it; "
                        "without --session the next free label is used)");
    }
    for (auto& b : protocol.blocks) {
      if (b.kind == BlockKind::Task && !b.seed) b.seed = seed_or_fresh(std::nullopt);
    }
  }

  record_participant(req.dataset, req.subject, complete_participant(req));
  if (!req.resume) {
    const fs::path copy = protocol_copy(req.dataset, req.subject, result.session);
    fs::create_directories(copy.parent_path());
    write_file_atomically(copy, read_text_file(req.protocol));
    write_file_atomically(resolved_protocol_copy(req.dataset, req.subject, result.session),
                          resolved_protocol_toml(protocol));
  }

  const acq::SessionPaths session_paths{req.dataset, req.subject, result.session, "", std::nullopt};
  std::vector<RecordedRun> recorded = session_runs(session_paths, console);
  int next_run = 1;
  for (const auto& r : recorded) next_run = std::max(next_run, r.run + 1);
  auto done = [&](int block) {
    return std::any_of(recorded.begin(), recorded.end(), [&](const RecordedRun& r) {
      return r.block == block && run_finished(r.stop_reason);
    });
  };
  const int count = static_cast<int>(protocol.blocks.size());
  int start = 0;
  while (start < count && (protocol.blocks[start].kind == BlockKind::Break || done(start))) {
    ++start;
  }
  // Resumed: the breaks before the first block left to do were held already.
  if (req.resume) {
    if (start == count) {
      throw InputError("sub-" + req.subject + "/ses-" + result.session +
                       ": every block is done; nothing to resume");
    }
    console << "resuming sub-" << req.subject << "/ses-" << result.session << " at block "
            << start + 1 << " (" << protocol.blocks[start].name << ") as run " << next_run << "\n";
  } else {
    start = 0;
    console << "study " << protocol.file.string() << ": sub-" << req.subject << "/ses-"
            << result.session << ", " << count << " blocks\n";
  }

  TerminalKeys keys;
  OperatorConsole operator_console(console, console_is_terminal, keys);
  bool quit = false;
  bool break_shown = false;  // the break after a run, held on that run's presenter
  std::unique_ptr<stimulus::GlWindow> window;  // one for the whole study, not one per block
  for (int i = start; i < count && !quit; ++i) {
    const ProtocolBlock& b = protocol.blocks[i];
    if (b.kind == BlockKind::Break) {
      if (!break_shown && hold_break(b, nullptr, keys, console) == BreakEnd::Quit) quit = true;
      break_shown = false;
      continue;
    }
    if (done(i)) continue;
    RunRequest r = block_request(req, protocol, result.session, b, i, next_run);
    const ProtocolBlock* next = i + 1 < count ? &protocol.blocks[i + 1] : nullptr;
    operator_console.set_after_run([&](stimulus::Presenter& presenter) {
      break_shown = false;
      if (next && next->kind == BlockKind::Break) {
        break_shown = true;
        if (hold_break(*next, &presenter, keys, console) == BreakEnd::Quit) quit = true;
      } else if (!next) {
        show_end(protocol.end_message, presenter, console);
      }
    });
    r.observer = &operator_console;
    r.kept_window = &window;
    operator_console.begin_block(b.name + (b.practice ? " (practice)" : ""), i + 1, count);
    const RunResult run = run_session(r);
    ++next_run;
    add_scan_of(run);
    result.runs.push_back(run);
    recorded.push_back({run.paths.run.value_or(0), i, run.stop_reason});
    console << "run " << *run.paths.run << " " << b.name << ": " << run.stop_reason << "\n";
    if (run.exit_code != kExitOk) {
      result.exit_code = run.exit_code;
      result.stop_reason = run.stop_reason;
      break;
    }
    if (acq::interrupt_requested() || run.command == RunCommand::Quit) {
      quit = true;
    } else if (run.command == RunCommand::Pause) {
      console << "paused: Enter runs block " << b.name
              << " again as a new run, q stops the study\n";
      for (;;) {
        const auto k = keys.poll();
        if (acq::interrupt_requested() || (k && (*k == 'q' || *k == 'Q'))) {
          quit = true;
          break;
        }
        if (k && (*k == '\n' || *k == '\r' || *k == ' ')) {
          --i;  // the same block again
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }
  result.complete = true;
  for (int i = 0; i < count; ++i) {
    if (protocol.blocks[i].kind == BlockKind::Task && !done(i)) result.complete = false;
  }
  if (result.stop_reason.empty()) {
    result.stop_reason =
        result.complete ? "every block done" : "stopped before the end (--resume continues it)";
  }
  summarize_session(req.dataset, req.subject, result.session, out);
  return result;
}

}  // namespace chaserig::experiments
