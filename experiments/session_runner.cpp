// The experiment loop: setup (clock, schedule from the seed or the device's recording, presenter,
// writer), the one acquisition pipeline, and close (event durations, facts, the frame log).
#include "experiments/session_runner.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "acquisition/clock.hpp"
#include "acquisition/interrupt.hpp"
#include "acquisition/pipeline/pipeline.hpp"
#include "acquisition/registry.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/commands.hpp"
#include "stimulus/frame_log.hpp"
#include "stimulus/headless_presenter.hpp"
#include "stimulus/window_display.hpp"
#include "stimulus/window_presenter.hpp"

namespace chaserig::experiments {

namespace acq = acquisition;
namespace fs = std::filesystem;

namespace {

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

acq::TargetEvent to_event(const stimulus::Onset& o, acq::TimeNs t0, double planned_duration_s,
                          const std::optional<BlockRun>& block) {
  acq::TargetEvent e;
  if (block) {
    e.block = block->name;
    e.trial = o.index + 1;
    e.practice = block->practice;
  }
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

// Where the window's frame-interval log goes: beside the simulator's truth, under derivatives/,
// which BIDS leaves to tools.
fs::path frame_log_path(const acq::SessionPaths& p) {
  return p.dataset / "derivatives" / "chaserig-stimulus" / ("sub-" + p.subject) /
         ("ses-" + p.session) / (p.prefix() + "_frames.tsv");
}

acq::FrameMapping mapping_of(const Eigen::Matrix4d& T) {
  acq::FrameMapping m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) m.m[r][c] = T(r, c);
  }
  return m;
}

nlohmann::json calibration_facts(const calibration::CalibrationFile& c, const std::string& file) {
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    T.push_back({c.T_screen_from_capture(r, 0), c.T_screen_from_capture(r, 1),
                 c.T_screen_from_capture(r, 2), c.T_screen_from_capture(r, 3)});
  }
  return {{"File", file},
          {"Kind", c.kind},
          {"Rms_mm", c.rms_mm},
          {"Created", c.created},
          {"Device", c.device},
          {"T_screen_from_capture", T},
          {"UncalibratedChannels", "capture_x, capture_y, capture_z (the device's own frame)"}};
}

constexpr acq::TimeNs kInlineReadTimeout = 100'000'000;  // 0.1 s: the loop stays responsive
// A threaded loop without a window wakes this often to show what is due and log it.
constexpr acq::TimeNs kThreadedPollWait = 5'000'000;
// At the end the loop waits this long for the device's first sample timed past it, so every
// sample timed before the end is recorded however late it arrives (a tracker's latency), as a
// replay of the raw capture records it; a device silent then ends the run here.
constexpr acq::TimeNs kEndGrace = 500'000'000;
// How often an observer hears of the run (rig clock), and the silence that counts as untracked.
constexpr acq::TimeNs kProgressInterval = 200'000'000;
constexpr acq::TimeNs kTrackedGap = 100'000'000;

}  // namespace

RunResult run_session(const RunRequest& req) {
  // From the start, so Ctrl-C during device start-up or the intro ends the run too.
  acq::InterruptScope interrupt_scope;
  // Everything that can be refused is checked before a window opens or a file is written.
  const acq::ResolvedDevice device = acq::resolve_device(req.device_uri);
  acq::check_bids_label(req.subject, "subject");
  acq::check_bids_label(req.session, "session");
  std::optional<calibration::DisplayGeometry> file_display;
  if (req.display_file) file_display = calibration::load_display(*req.display_file);
  std::optional<calibration::CalibrationFile> calib;
  if (req.calibration_json) {
    calib = calibration::calibration_from_json(*req.calibration_json, req.calibration_origin);
  }
  if (req.calibration_file) calib = calibration::read_calibration(req.calibration_file->string());
  if (req.window.manual && req.presenter == PresenterChoice::Headless) {
    throw std::invalid_argument(
        "--schedule manual needs the window presenter (--presenter window)");
  }
  if (req.window.manual && req.jumps) {
    throw std::invalid_argument("--schedule manual has no schedule: give --duration, not --jumps");
  }
  std::unique_ptr<stimulus::GlWindow> window;
  if (req.kept_window && *req.kept_window && !(*req.kept_window)->close_requested()) {
    window = std::move(*req.kept_window);
  } else {
    window = open_window(req.presenter, req.monitor, file_display);
  }
  if (!window && req.window.manual) {
    throw stimulus::DisplayUnavailable("--schedule manual needs a display for its window");
  }
  calibration::DisplayGeometry display;
  const std::string display_file_name = req.display_file ? req.display_file->string() : "";
  stimulus::DisplaySize display_size = stimulus::default_display_size();
  if (window) {
    display = stimulus::window_display(*window, file_display, display_file_name);
    display_size = stimulus::window_display_size(*window, file_display, display_file_name);
  } else if (file_display) {
    display = *file_display;
    display_size = stimulus::file_display_size(display_file_name);
  }

  // A window follows real time: its frames are the world's.
  const bool realtime = req.realtime || device.paced_by_world() || window != nullptr;
  const std::unique_ptr<acq::Clock> clock = acq::make_run_clock(realtime);
  // Live runs read the device on a thread of their own; a manual clock steps it inline.
  const bool threaded = !clock->is_manual();

  acq::TargetFeedRelay feed;  // attached to the presenter once it exists
  acq::SourceContext ctx;
  ctx.clock = clock.get();
  ctx.targets = &feed;
  ctx.output = acq::SessionOutput{req.dataset, req.subject, req.session, true,
                                  req.block ? std::optional<int>(req.block->run) : std::nullopt};
  const auto centre = display.centre_m();
  ctx.rest_position_m = {centre[0], centre[1], 0.0};
  ctx.display_size_m = std::array<double, 2>{display.width_m, display.height_m};
  ctx.seed = req.seed;
  if (calib) ctx.to_screen = mapping_of(calib->T_screen_from_capture);
  std::unique_ptr<acq::Source> source = device.open(ctx);
  const acq::SourceInfo& info = source->info();
  const acq::RecordedStimulus* recorded = source->recorded_stimulus();
  const bool own_recording = recorded != nullptr;
  if (!recorded && req.recorded_schedule) recorded = &*req.recorded_schedule;
  if (recorded && req.window.manual) {
    throw std::invalid_argument("--schedule manual has no schedule, but " + info.uri +
                                " brings its recorded one");
  }
  if (recorded && !window && !file_display && recorded->display.is_object()) {
    display = calibration::display_from_json(recorded->display,
                                             info.uri + ": the recording's ChaseRig.Display");
    display_size = {"the replayed recording's ChaseRig.Display", {}};
  }
  // A window's size is what the subject sees at, so where it came from is said aloud.
  if (window || !display_size.warnings.empty()) {
    stimulus::print_display_size(display, display_size, std::cerr);
  }

  std::optional<double> end_s = req.duration_s;
  std::vector<stimulus::ScheduledTarget> schedule;
  if (recorded) {
    for (const auto& e : recorded->events) {
      schedule.push_back({e.index, e.onset_s, e.duration_s, e.x_m, e.y_m});
    }
    // To where the recorded session stopped (its last target's end), not past it: what a raw
    // capture holds after the stop was never recorded by the live run.
    if (!end_s && !schedule.empty()) end_s = stimulus::schedule_end_s(schedule);
    // A recording that ended with its device's stream ended at its last sample, which the
    // events keep only to the microsecond: the end is just past that sample, so it is kept.
    if (!req.duration_s && recorded->last_sample_s) {
      end_s = std::max(end_s.value_or(0.0), *recorded->last_sample_s + 1e-9);
    }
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

  // The presenter holds the schedule; the loop keeps only what it needs of it (8 bytes a target).
  const std::size_t targets = schedule.size();
  const double schedule_end = stimulus::schedule_end_s(schedule);
  std::vector<double> planned_durations;
  planned_durations.reserve(targets);
  for (const auto& t : schedule) planned_durations.push_back(t.duration_s);
  std::unique_ptr<stimulus::Presenter> presenter;
  stimulus::WindowPresenter* window_presenter = nullptr;  // the same object, for its frame log
  const char* presenter_name = window ? "window" : "headless";
  if (window) {
    auto wp = std::make_unique<stimulus::WindowPresenter>(std::move(window), display,
                                                          std::move(schedule), req.window, *clock);
    window_presenter = wp.get();
    presenter = std::move(wp);
  } else {
    presenter = std::make_unique<stimulus::HeadlessPresenter>(std::move(schedule), display);
  }
  // Inline, the source watches the presenter itself; threaded, it reads what the loop published.
  acq::PublishedTargets published;
  feed.attach(threaded ? static_cast<acq::TargetFeed*>(&published) : presenter.get());

  acq::SessionPaths paths = ctx.output->paths(acq::to_bids_label(info.tracking_system));
  acq::SessionMetadata meta;
  meta.tracking_system_name = info.model.empty() ? info.scheme : info.model;
  meta.manufacturer = info.manufacturer;
  meta.model = info.model;
  meta.nominal_rate_hz = info.nominal_rate_hz;
  meta.display = calibration::display_to_json(display);
  meta.channels = info.channels;
  meta.position_frame = info.position_frame;
  meta.blocks = req.block.has_value();
  acq::PipelineOptions pipeline_options;
  pipeline_options.threaded = threaded;
  if (calib) {
    pipeline_options.to_screen = ctx.to_screen;
    meta.channels.capture_position = true;
    meta.position_frame = acq::PositionFrame::Screen;
  }
  meta.chaserig = {
      {"Device", req.device_uri},
      {"Seed", req.seed},
      {"Presenter", presenter_name},
      {"DisplaySize", display_size.to_json()},
      {"Pacing", realtime ? "realtime" : "asap"},
      {"Acquisition", threaded ? "acquisition thread, bounded queue"
                               : "inline on a manual clock (the samples' times set the pace)"},
      {"Schedule",
       {{"MinInterval_s", req.schedule.min_interval_s},
        {"MaxInterval_s", req.schedule.max_interval_s},
        {"Margin_m", req.schedule.margin_m},
        {"Source", own_recording ? "the replayed recording's events"
                   : recorded    ? req.recorded_schedule_origin
                                 : "generated from the seed"},
        {"Targets", targets}}},
      {"StopReason", "recording (interrupted if this remains)"},
      {"Calibration",
       calib ? calibration_facts(*calib, req.calibration_file ? req.calibration_file->string()
                                                              : req.calibration_origin)
             : nlohmann::json("none")},
      {"StartedAtUnix_s", unix_now_s()}};  // until latency 0 is known (set_started_at)
  meta.chaserig.update(req.extra_facts);
  if (req.block) {
    meta.chaserig["Block"] = {
        {"Name", req.block->name},
        {"Index", req.block->index},
        {"Run", req.block->run},
        {"Practice", req.block->practice},
        {"ForAnalysis", !req.block->practice},
        {"Protocol", req.block->protocol},
        {"Note", req.block->practice
                     ? "A practice block: recorded, not for analysis (events column practice = 1)"
                     : "A task block, for analysis"}};
    if (!req.block->instructions.empty()) presenter->set_instructions(req.block->instructions);
  }
  // Refuses an existing session (OutputError) before anything is recorded, so nothing is lost.
  acq::SessionWriter writer(paths, meta);

  RunResult result;
  result.paths = paths;
  result.presenter = presenter_name;
  const bool started = presenter->run_intro();
  const acq::TimeNs t0 = clock->now();
  if (started) writer.set_started_at(unix_now_s());
  acq::TimeNs stop_ns = t0;
  acq::TimeNs last_sample_ns = t0;
  acq::TimeNs last_valid_ns = t0;
  acq::TimeNs next_progress_ns = t0;
  bool output_failed = false;
  acq::TimeNs onset_cutoff = INT64_MAX;  // at the end: onsets flipped after the stop are dropped
  auto log_onsets = [&] {
    for (const auto& o : presenter->take_onsets()) {
      if (o.time_ns >= onset_cutoff) continue;
      writer.finish_last_event(acq::seconds_from_ns(o.time_ns - t0));
      const auto i = static_cast<std::size_t>(o.index);
      writer.write_event(to_event(o, t0, i < targets ? planned_durations[i] : 0.0, req.block));
      if (threaded) published.publish({o.index, o.time_ns, {o.x_m, o.y_m}});
    }
  };
  auto fail_output = [&](const std::exception& e) {
    result.stop_reason = std::string("output failed: ") + e.what();
    result.exit_code = kExitOutput;
    output_failed = true;
    stop_ns = last_sample_ns;
  };

  pipeline_options.origin_ns = t0;
  acq::Pipeline pipeline(*source, *clock, pipeline_options);
  const acq::TimeNs end_ns = end_s ? t0 + acq::ns_from_seconds(*end_s) : INT64_MAX;
  onset_cutoff = end_ns;
  auto progress_at = [&](acq::TimeNs now) {
    RunProgress p;
    p.elapsed_s = acq::seconds_from_ns(now - t0);
    if (end_ns != INT64_MAX) p.end_s = acq::seconds_from_ns(end_ns - t0);
    p.samples = writer.totals().samples;
    p.invalid = writer.totals().invalid;
    p.dropped = writer.totals().dropped;
    p.nominal_rate_hz = info.nominal_rate_hz;
    const acq::TimeNs lost = now - last_valid_ns;
    p.tracking_lost_s = lost > kTrackedGap ? acq::seconds_from_ns(lost) : 0.0;
    return p;
  };
  const std::string end_reached =
      req.jumps ? "all " + std::to_string(targets) + " targets shown" : "duration reached";
  if (!started) {
    result.stop_reason = acq::interrupt_requested()
                             ? "interrupted by signal before the first target"
                             : "ended by the operator (Esc) before the first target";
  } else {
    presenter->start(t0);
    try {
      pipeline.start();
    } catch (...) {
      writer.discard();  // nothing was recorded: the same session can be tried again
      throw;
    }
    std::vector<acq::Delivered> batch;
    for (bool done = false; !done;) {
      if (acq::interrupt_requested()) {
        result.stop_reason = "interrupted by signal";
        stop_ns = clock->now();
        break;
      }
      if (threaded) {
        try {
          presenter->update(clock->now());
          log_onsets();
        } catch (const std::runtime_error& e) {
          fail_output(e);
          break;
        }
        if (presenter->quit_requested()) {
          result.stop_reason = "ended by the operator (Esc)";
          stop_ns = clock->now();
          break;
        }
      }
      batch.clear();
      const acq::TimeNs wait = !threaded                 ? kInlineReadTimeout
                               : presenter->paces_loop() ? 0
                                                         : kThreadedPollWait;
      const acq::PipelineState state = pipeline.poll(batch, wait);
      for (const acq::Delivered& d : batch) {
        const acq::Sample& s = d.sample;
        if (s.host_time_ns >= end_ns) {
          result.stop_reason = end_reached;
          stop_ns = end_ns;
          done = true;
          break;
        }
        try {
          // Inline, each sample shows what is due at its time before it is written.
          if (!threaded) {
            presenter->update(s.host_time_ns);
            log_onsets();
          }
          writer.count_dropped(d.dropped_before);
          writer.write_sample(acq::seconds_from_ns(s.host_time_ns - t0), s, t0);
          writer.checkpoint();
        } catch (const std::runtime_error& e) {
          fail_output(e);
          done = true;
          break;
        }
        last_sample_ns = s.host_time_ns;
        if (s.valid) last_valid_ns = s.host_time_ns;
        if (req.window.feedback_cursor) {
          presenter->show_feedback(
              s.valid ? std::optional<std::array<double, 2>>({s.position_m[0], s.position_m[1]})
                      : std::nullopt);
        }
      }
      if (done) break;
      if (req.observer) {
        const acq::TimeNs now = threaded ? clock->now() : last_sample_ns;
        if (now >= next_progress_ns) {
          next_progress_ns = now + kProgressInterval;
          result.command = req.observer->progress(progress_at(now));
          if (result.command != RunCommand::Continue) {
            result.stop_reason = result.command == RunCommand::Abort ? "aborted by the operator"
                                 : result.command == RunCommand::Pause
                                     ? "paused by the operator (the block is run again)"
                                     : "study stopped by the operator";
            stop_ns = now;
            break;
          }
        }
      }
      if (state == acq::PipelineState::Ended) {
        result.stop_reason = pipeline.end_reason();
        // What was recorded sets the end; a replay's last target was shown until the original
        // end, which its schedule remembers.
        stop_ns = last_sample_ns;
        if (recorded) {
          stop_ns = std::max(stop_ns, t0 + acq::ns_from_seconds(schedule_end));
        }
        stop_ns = std::min(stop_ns, end_ns);
        break;
      }
      if (state == acq::PipelineState::Failed) {
        result.stop_reason = pipeline.end_reason();
        result.exit_code = kExitDevice;
        stop_ns = last_sample_ns;
        break;
      }
      if (end_ns != INT64_MAX && clock->now() >= end_ns + kEndGrace) {
        result.stop_reason = end_reached;
        stop_ns = end_ns;
        break;
      }
    }
  }
  pipeline.stop();
  result.faults = pipeline.faults();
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
    if (auto own = source->session_facts(); !own.empty()) facts["Device"] = own;
    if (const auto hz = presenter->refresh_rate_hz()) writer.set_screen_refresh_rate(*hz);
    writer.close(facts);
    if (window_presenter) {
      result.frame_log = frame_log_path(paths);
      stimulus::write_frame_log(window_presenter->frame_log(), t0, *result.frame_log);
    }
    if (req.observer) req.observer->after_run(*presenter);
  } catch (const std::runtime_error& e) {
    result.stop_reason += std::string("; closing failed: ") + e.what() +
                          " (run chaserig recover on the session when there is space)";
    result.exit_code = kExitOutput;
  }
  if (window_presenter && req.kept_window) *req.kept_window = window_presenter->release_window();

  result.totals = writer.totals();
  result.duration_s = acq::seconds_from_ns(stop_ns - t0);
  result.truth = info.ground_truth;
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
