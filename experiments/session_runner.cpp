// The experiment loop: clock choice (manual when nothing real sets the pace), schedule (generated,
// or a replayed session's events), event durations from successive onsets, clean stop on signals.
#include "experiments/session_runner.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "acquisition/clock.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "acquisition/registry.hpp"
#include "acquisition/sample_guard.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/commands.hpp"
#include "fitting/core/json_file.hpp"
#include "stimulus/frame_log.hpp"
#include "stimulus/headless_presenter.hpp"
#include "stimulus/window_display.hpp"
#include "stimulus/window_presenter.hpp"

namespace chaserig::experiments {

namespace acq = acquisition;
namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested = true; }

// Installs SIGINT/SIGTERM handlers for the loop's lifetime, so Ctrl-C ends a session cleanly.
class StopSignals {
 public:
  StopSignals() {
    g_stop_requested = false;
    old_int_ = std::signal(SIGINT, request_stop);
    old_term_ = std::signal(SIGTERM, request_stop);
  }
  ~StopSignals() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

struct ReplayStimulus {
  std::vector<stimulus::ScheduledTarget> schedule;
  std::optional<calibration::DisplayGeometry> display;
};

// A replayed session brings its own schedule (its events) and display geometry.
ReplayStimulus replay_stimulus(const acq::DeviceUri& uri) {
  ReplayStimulus r;
  const acq::SessionPaths original = acq::paths_from_motion_tsv(uri.path());
  if (fs::exists(original.events_tsv())) {
    for (const auto& e : acq::read_events(original.events_tsv())) {
      r.schedule.push_back({e.index, e.onset_s, e.duration_s, e.x_m, e.y_m});
    }
  }
  if (fs::exists(original.events_json())) {
    const auto sidecar = read_json_file(original.events_json());
    if (sidecar.contains("ChaseRig") && sidecar["ChaseRig"].contains("Display")) {
      r.display = calibration::display_from_json(
          sidecar["ChaseRig"]["Display"], original.events_json().string() + " ChaseRig.Display");
    }
  }
  return r;
}

acq::TargetEvent to_event(const stimulus::Onset& o, acq::TimeNs t0, double planned_duration_s) {
  acq::TargetEvent e;
  e.index = o.index;
  e.onset_s = acq::seconds_from_ns(o.time_ns - t0);
  e.duration_s = planned_duration_s;
  e.x_m = o.x_m;
  e.y_m = o.y_m;
  e.px_x = o.px_x;
  e.px_y = o.px_y;
  e.frame = o.frame;
  return e;
}

constexpr int kMaxReconnects = 3;

// Reopens a device after an error, where it allows; false when it cannot be reopened.
bool reconnect(acq::Source& source, int& attempts_left) {
  while (attempts_left-- > 0) {
    try {
      source.stop();
      source.start();
      std::cerr << "chaserig: warning: device reopened\n";
      return true;
    } catch (const std::exception& e) {
      std::cerr << "chaserig: warning: reopening failed: " << e.what() << "\n";
    }
  }
  return false;
}

// Where the window's frame-interval log goes: beside the simulator's truth, under derivatives/,
// which BIDS leaves to tools.
fs::path frame_log_path(const acq::SessionPaths& p) {
  return p.dataset / "derivatives" / "chaserig-stimulus" / ("sub-" + p.subject) /
         ("ses-" + p.session) / (p.prefix() + "_frames.tsv");
}

}  // namespace

RunResult run_session(const RunRequest& req) {
  const acq::DeviceUri uri = acq::DeviceUri::parse(req.device_uri);
  const acq::DeviceScheme& scheme = acq::checked_scheme(uri);
  const bool is_replay = uri.scheme() == "replay";

  ReplayStimulus replay;
  if (is_replay) replay = replay_stimulus(uri);
  std::optional<calibration::DisplayGeometry> file_display;
  if (req.display_file) file_display = calibration::load_display(*req.display_file);
  if (req.window.manual && req.presenter == PresenterChoice::Headless) {
    throw std::invalid_argument(
        "--schedule manual needs the window presenter (--presenter window)");
  }
  if (req.window.manual && (req.jumps || is_replay)) {
    throw std::invalid_argument(
        "--schedule manual has no schedule: give --duration, not --jumps or a replay");
  }
  std::unique_ptr<stimulus::GlWindow> window =
      open_window(req.presenter, req.monitor, file_display);
  if (!window && req.window.manual) {
    throw stimulus::DisplayUnavailable("--schedule manual needs a display for its window");
  }
  calibration::DisplayGeometry display;
  if (window) {
    display = stimulus::window_display(*window, file_display,
                                       req.display_file ? req.display_file->string() : "");
  } else if (file_display) {
    display = *file_display;
  } else if (replay.display) {
    display = *replay.display;
  }

  std::optional<double> end_s = req.duration_s;
  std::vector<stimulus::ScheduledTarget> schedule;
  if (is_replay) {
    schedule = replay.schedule;
  } else if (req.window.manual) {
    if (!end_s) end_s = kDefaultDuration_s;
  } else {
    stimulus::ScheduleOptions so = req.schedule;
    so.seed = req.seed;
    if (!req.jumps && !end_s) end_s = kDefaultDuration_s;
    schedule =
        stimulus::generate_schedule(so, display, req.jumps, req.jumps ? std::nullopt : end_s);
    if (req.jumps) end_s = stimulus::schedule_end_s(schedule);
  }

  // A window follows real time: its frames are the world's.
  const bool realtime = req.realtime || scheme.paced_by_world(uri) || window != nullptr;
  const std::unique_ptr<acq::Clock> clock = acq::make_run_clock(realtime);

  std::unique_ptr<stimulus::Presenter> presenter;
  stimulus::WindowPresenter* window_presenter = nullptr;  // the same object, for its frame log
  const char* presenter_name = window ? "window" : "headless";
  if (window) {
    auto wp = std::make_unique<stimulus::WindowPresenter>(std::move(window), display, schedule,
                                                          req.window, *clock);
    window_presenter = wp.get();
    presenter = std::move(wp);
  } else {
    presenter = std::make_unique<stimulus::HeadlessPresenter>(schedule, display);
  }
  acq::SourceContext ctx;
  ctx.clock = clock.get();
  ctx.targets = presenter.get();
  ctx.output = acq::SessionOutput{req.dataset, req.subject, req.session};
  const auto centre = display.centre_m();
  ctx.rest_position_m = {centre[0], centre[1], 0.0};
  ctx.seed = req.seed;
  acq::check_bids_label(req.subject, "subject");
  acq::check_bids_label(req.session, "session");
  std::unique_ptr<acq::Source> source = scheme.open(uri, ctx);
  const acq::SourceInfo& info = source->info();

  std::optional<calibration::CalibrationFile> calib;
  if (req.calibration_file) calib = calibration::read_calibration(req.calibration_file->string());

  acq::SessionPaths paths{req.dataset, req.subject, req.session,
                          acq::to_bids_label(info.tracking_system)};
  acq::SessionMetadata meta;
  meta.tracking_system_name = info.model.empty() ? info.scheme : info.model;
  meta.manufacturer = info.manufacturer;
  meta.model = info.model;
  meta.nominal_rate_hz = info.nominal_rate_hz;
  meta.display = calibration::display_to_json(display);
  meta.chaserig = {
      {"Device", req.device_uri},
      {"Seed", req.seed},
      {"Presenter", presenter_name},
      {"Pacing", realtime ? "realtime" : "asap"},
      {"Schedule",
       {{"MinInterval_s", req.schedule.min_interval_s},
        {"MaxInterval_s", req.schedule.max_interval_s},
        {"Margin_m", req.schedule.margin_m},
        {"Targets", schedule.size()}}},
      {"StopReason", "recording (interrupted if this remains)"},
      {"Calibration",
       calib ? nlohmann::json{{"File", req.calibration_file->string()},
                              {"Kind", calib->kind},
                              {"Rms_mm", calib->rms_mm},
                              {"Created", calib->created}}
             : nlohmann::json("none: positions are in the device's own frame unless it is the "
                              "simulator or a replay")},
      {"StartedAtUnix_s",
       std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()}};
  std::optional<acq::SessionWriter> writer_slot;
  try {
    writer_slot.emplace(paths, meta);
  } catch (const std::runtime_error& e) {
    // Refuse to start: nothing has been recorded yet, so nothing is lost.
    const bool exists = std::string(e.what()).find("already recorded") != std::string::npos;
    throw CommandFailed(e.what(), exists ? kExitInput : kExitOutput);
  }
  acq::SessionWriter& writer = *writer_slot;

  RunResult result;
  result.paths = paths;
  result.presenter = presenter_name;
  StopSignals signals;
  const bool started = presenter->run_intro();
  const acq::TimeNs t0 = clock->now();
  presenter->start(t0);
  source->start();

  acq::TimeNs onset_cutoff = INT64_MAX;  // at the end: onsets flipped after the stop are dropped
  auto log_onsets = [&] {
    for (const auto& o : presenter->take_onsets()) {
      if (o.time_ns >= onset_cutoff) continue;
      writer.finish_last_event(acq::seconds_from_ns(o.time_ns - t0));
      const auto i = static_cast<std::size_t>(o.index);
      writer.write_event(to_event(o, t0, i < schedule.size() ? schedule[i].duration_s : 0.0));
    }
  };

  constexpr acq::TimeNs kReadTimeout = 100'000'000;  // 0.1 s: the loop stays responsive
  const acq::TimeNs end_ns = end_s ? t0 + acq::ns_from_seconds(*end_s) : INT64_MAX;
  acq::SampleGuard guard;
  bool output_failed = false;
  int reconnects_left = kMaxReconnects;
  acq::TimeNs stop_ns = t0;
  acq::Sample s;
  // Writes a sample (after showing what is due at its time, when the source sets the pace);
  // false when the output failed (a full disk or a lost drive): the session stops cleanly and
  // what reached the disk stays readable.
  auto record = [&](const acq::Sample& r, bool update_presenter) {
    try {
      if (update_presenter) {
        presenter->update(r.host_time_ns);
        log_onsets();
      }
      writer.count_dropped(guard.dropped_before_last());
      writer.write_sample(acq::seconds_from_ns(r.host_time_ns - t0), r.position_m, r.valid);
      writer.checkpoint();
    } catch (const std::runtime_error& e) {
      result.stop_reason = std::string("output failed: ") + e.what();
      result.exit_code = kExitOutput;
      output_failed = true;
      return false;
    }
    stop_ns = r.host_time_ns;
    if (req.window.feedback_cursor) {
      presenter->show_feedback(
          r.valid ? std::optional<std::array<double, 2>>({r.position_m[0], r.position_m[1]})
                  : std::nullopt);
    }
    return true;
  };
  enum class Next { Retry, Stop };
  // What a read that returned no sample means: end of stream, or a device error (reconnected
  // when it can be). Timeouts are the caller's.
  auto after_failed_read = [&](acq::ReadStatus st) {
    if (st == acq::ReadStatus::EndOfStream) {
      result.stop_reason = "end of stream";
      // A replay ends at its last sample, but its last target was shown until the original end.
      stop_ns = std::max(stop_ns, t0 + acq::ns_from_seconds(schedule_end_s(schedule)));
      stop_ns = std::min(stop_ns, end_ns);
      return Next::Stop;
    }
    guard.note_disconnect();
    const std::string why = source->error();
    std::cerr << "chaserig: warning: device error: " << why << "\n";
    if (reconnect(*source, reconnects_left)) {
      guard.note_reconnect();
      return Next::Retry;
    }
    result.stop_reason = "device error: " + why;
    result.exit_code = kExitDevice;
    stop_ns = clock->now();
    return Next::Stop;
  };
  if (!started) {
    result.stop_reason = "ended by the operator (Esc) before the first target";
  } else if (presenter->paces_loop()) {
    // One frame per turn; the source is drained without waiting, its samples keep their times.
    for (bool done = false; !done;) {
      if (g_stop_requested) {
        result.stop_reason = "interrupted by signal";
        stop_ns = clock->now();
        break;
      }
      try {
        presenter->update(clock->now());
        log_onsets();
      } catch (const std::runtime_error& e) {
        result.stop_reason = std::string("output failed: ") + e.what();
        result.exit_code = kExitOutput;
        output_failed = true;
        break;
      }
      if (presenter->quit_requested()) {
        result.stop_reason = "ended by the operator (Esc)";
        stop_ns = clock->now();
        break;
      }
      for (;;) {
        const acq::ReadStatus st = source->read(s, 0);
        if (st == acq::ReadStatus::Timeout) {
          guard.note_silence(clock->now());
          break;
        }
        if (st != acq::ReadStatus::Ok) {
          if (after_failed_read(st) == Next::Retry) continue;
          done = true;
          break;
        }
        if (s.host_time_ns >= end_ns) {
          result.stop_reason = "duration reached";
          stop_ns = end_ns;
          done = true;
          break;
        }
        if (guard.admit(s) && !record(s, false)) {
          done = true;
          break;
        }
      }
      if (!done && clock->now() >= end_ns) {
        result.stop_reason = "duration reached";
        stop_ns = end_ns;
        done = true;
      }
    }
  } else {
    // The source sets the pace: each sample shows what is due at its time.
    for (;;) {
      if (g_stop_requested) {
        result.stop_reason = "interrupted by signal";
        stop_ns = clock->now();
        break;
      }
      const acq::ReadStatus st = source->read(s, kReadTimeout);
      if (st == acq::ReadStatus::Ok) {
        if (s.host_time_ns >= end_ns) {
          result.stop_reason = "duration reached";
          stop_ns = end_ns;
          break;
        }
        if (!guard.admit(s)) continue;
        if (calib && s.valid) {
          const auto p = calibration::apply(calib->T_screen_from_capture,
                                            {s.position_m[0], s.position_m[1], s.position_m[2]});
          s.position_m = {p[0], p[1], p[2]};
        }
        if (!record(s, true)) break;
      } else if (st == acq::ReadStatus::Timeout) {
        guard.note_silence(clock->now());
        if (clock->now() >= end_ns) {
          result.stop_reason = "duration reached";
          stop_ns = end_ns;
          break;
        }
      } else if (after_failed_read(st) == Next::Stop) {
        break;
      }
    }
  }
  source->stop();
  result.faults = guard.faults();
  try {
    if (!output_failed) {
      // A window draws a frame per update, so only the headless presenter is asked to catch up.
      if (!presenter->paces_loop()) presenter->update(stop_ns - 1);
      onset_cutoff = stop_ns;
      log_onsets();
    }
    writer.finish_last_event(acq::seconds_from_ns(stop_ns - t0));
    nlohmann::json facts = presenter->session_facts();
    facts["StopReason"] = result.stop_reason;
    facts["DeviceFaults"] = result.faults.to_json();
    if (const auto hz = presenter->refresh_rate_hz()) writer.set_screen_refresh_rate(*hz);
    writer.close(facts);
    if (window_presenter) {
      result.frame_log = frame_log_path(paths);
      stimulus::write_frame_log(window_presenter->frame_log(), t0, *result.frame_log);
    }
  } catch (const std::runtime_error& e) {
    result.stop_reason += std::string("; closing failed: ") + e.what() +
                          " (run chaserig recover on the session when there is space)";
    result.exit_code = kExitOutput;
  }

  result.totals = writer.totals();
  result.duration_s = acq::seconds_from_ns(stop_ns - t0);
  if (uri.scheme() == "sim") result.truth = paths.sim_truth_json();
  return result;
}

void print_run_summary(const RunResult& r, std::ostream& out) {
  if (r.presenter != "headless") out << "presenter " << r.presenter << "\n";
  out << "session   " << r.paths.session_dir().string() << "\n"
      << "motion    " << r.paths.motion_tsv().string() << "\n"
      << "events    " << r.paths.events_tsv().string() << "\n";
  if (r.truth) out << "truth     " << r.truth->string() << "\n";
  if (r.frame_log) out << "frames    " << r.frame_log->string() << "\n";
  out << "recorded  " << r.totals.samples << " samples over " << r.duration_s << " s ("
      << r.totals.effective_rate_hz() << " Hz effective), " << r.totals.events << " targets, "
      << r.totals.dropped << " dropped, " << r.totals.invalid << " invalid\n";
  if (r.faults.any()) out << "faults    " << r.faults.to_json().dump() << "\n";
  out << "stopped   " << r.stop_reason << "\n";
}

}  // namespace chaserig::experiments
