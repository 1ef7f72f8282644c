// `chaserig run`: record one session from a device into a Motion-BIDS dataset.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdint>
#include <iostream>
#include <optional>

#include "experiments/commands.hpp"
#include "experiments/run_seed.hpp"
#include "experiments/session_runner.hpp"
#include "experiments/study_runner.hpp"
#include "stimulus/colour.hpp"

namespace chaserig::experiments {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Record a chasing session from a device");
  auto req = std::make_shared<RunRequest>();
  auto duration = std::make_shared<double>(0.0);
  auto jumps = std::make_shared<int>(0);
  auto display = std::make_shared<std::string>();
  auto margin_mm = std::make_shared<double>(50.0);
  auto study = std::make_shared<StudyRequest>();
  auto protocol = std::make_shared<std::string>();
  auto* device = cmd->add_option("--device", req->device_uri, "Device URI (see chaserig devices)");
  auto* protocol_opt =
      cmd->add_option("--protocol", *protocol,
                      "Study protocol TOML: its blocks recorded as runs of one session, the next "
                      "free session label unless --session (annotated example: "
                      "experiments/protocols/example.toml)")
          ->check(CLI::ExistingFile);
  device->excludes(protocol_opt);
  cmd->add_option("--out", req->dataset, "Dataset folder (created if missing)")->required();
  const auto label = CLI::Validator(
      [](std::string& v) {
        for (char c : v) {
          if (!std::isalnum(static_cast<unsigned char>(c)))
            return std::string("'") + v + "' is not a BIDS label (letters and digits only)";
        }
        return v.empty() ? std::string("empty label") : std::string();
      },
      "LABEL");
  cmd->add_option("--subject", req->subject, "Subject label (letters and digits)")
      ->required()
      ->check(label);
  auto* session = cmd->add_option("--session", req->session,
                                  "Session label (letters and digits); with --protocol optional")
                      ->check(label);
  auto* resume = cmd->add_flag("--resume", study->resume,
                               "With --protocol: continue the subject's latest session (or "
                               "--session): finished blocks kept, an interrupted one recovered "
                               "and run again as a new run");
  resume->needs(protocol_opt);
  auto age = std::make_shared<double>(-1.0);
  auto sex = std::make_shared<std::string>();
  auto handedness = std::make_shared<std::string>();
  cmd->add_option("--age", *age, "With --protocol: the subject's age for participants.tsv, years")
      ->check(CLI::Range(0.0, 150.0))
      ->needs(protocol_opt);
  cmd->add_option("--sex", *sex, "With --protocol: male, female or other (M, F, O)")
      ->needs(protocol_opt);
  cmd->add_option("--handedness", *handedness,
                  "With --protocol: left, right or ambidextrous (L, R, A)")
      ->needs(protocol_opt);
  auto* dur = cmd->add_option("--duration", *duration, "Session length, s (default 60)")
                  ->check(CLI::Range(0.001, 7 * 24 * 3600.0));
  auto* jmp = cmd->add_option("--jumps", *jumps, "Number of targets to show")
                  ->check(CLI::Range(1, 10'000'000));
  dur->excludes(jmp);
  dur->excludes(protocol_opt);
  jmp->excludes(protocol_opt);
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  cmd->add_option("--seed", *seed,
                  "Seed of the schedule and of a simulated subject (default: a fresh one)");
  cmd->add_option("--display", *display,
                  "Display geometry JSON (default: with a window, the size the monitor reports, "
                  "checked and recorded; headless, the paper's 40-inch 1920x1080 panel)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--min-interval", req->schedule.min_interval_s, "Shortest jump interval, s")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--max-interval", req->schedule.max_interval_s, "Longest jump interval, s")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--margin-mm", *margin_mm, "Target margin from the display edges, mm")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_flag("--realtime", req->realtime, "Follow real time even with sim: or replay:");
  auto calibration = std::make_shared<std::string>();
  cmd->add_option("--calibration", *calibration,
                  "CALIB_JSON: record samples in the screen frame through its transform")
      ->check(CLI::ExistingFile);
  auto presenter = std::make_shared<PresenterOptions>();
  auto schedule = std::make_shared<std::string>("random");
  auto target_colour = std::make_shared<std::string>("white");
  auto background = std::make_shared<std::string>("black");
  auto no_intro = std::make_shared<bool>(false);
  stimulus::WindowPresenterOptions& w = req->window;
  add_presenter_options(cmd, *presenter);
  cmd->add_option("--schedule", *schedule,
                  "random (the jump schedule) or manual (mouse click/drag moves the target)")
      ->check(CLI::IsMember({"random", "manual"}))
      ->capture_default_str();
  cmd->add_option("--target-mm", w.target_diameter_mm, "Target circle diameter, mm")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  cmd->add_option("--target-colour", *target_colour, "Target colour: #rrggbb or a name")
      ->capture_default_str();
  cmd->add_option("--background", *background, "Background colour: #rrggbb or a name")
      ->capture_default_str();
  cmd->add_flag("--photodiode", w.photodiode,
                "Draw a corner square that flips black/white with every target change");
  cmd->add_option("--photodiode-mm", w.photodiode_mm, "Photodiode square edge, mm")
      ->check(CLI::Range(1.0, 200.0))
      ->capture_default_str();
  cmd->add_flag("--feedback", w.feedback_cursor, "Show a cursor at the tracked fingertip");
  cmd->add_flag("--no-intro", *no_intro, "Skip the instruction screen and countdown");
  cmd->add_option("--text-mm", w.text_mm,
                  "Height of a capital letter in the instructions and messages, mm")
      ->check(CLI::Range(1.0, 200.0))
      ->capture_default_str();
  cmd->add_option("--countdown", w.countdown_s, "Countdown before the first target, s")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  cmd->callback([=] {
    if (!protocol->empty()) {
      StudyRequest s = *study;
      s.protocol = *protocol;
      s.dataset = req->dataset;
      s.subject = req->subject;
      if (*session) s.session = req->session;
      s.realtime = req->realtime;
      if (*age >= 0) s.participant.age = *age;
      if (!sex->empty()) s.participant.sex = sex_level(*sex, "--sex");
      if (!handedness->empty())
        s.participant.handedness = handedness_level(*handedness, "--handedness");
      s.presenter = presenter->choice();
      s.monitor = presenter->monitor_index();
      s.window = req->window;
      s.window.intro = !*no_intro;
      s.window.target_colour = stimulus::parse_colour(*target_colour, "--target-colour");
      s.window.background = stimulus::parse_colour(*background, "--background");
      const StudyResult result = run_study(s, std::cout, std::cerr, ::isatty(STDERR_FILENO));
      std::cout << "study     sub-" << s.subject << "/ses-" << result.session << ": "
                << result.stop_reason << "\n";
      if (result.exit_code != kExitOk) throw CommandFailed(result.stop_reason, result.exit_code);
      return;
    }
    if (device->empty()) throw CLI::RequiredError("--device (or --protocol)");
    if (!*session) throw CLI::RequiredError("--session");
    RunRequest r = *req;
    r.seed = seed_or_fresh(*seed);
    if (*duration > 0) r.duration_s = *duration;
    if (*jumps > 0) r.jumps = *jumps;
    if (!display->empty()) r.display_file = *display;
    if (!calibration->empty()) r.calibration_file = *calibration;
    r.schedule.margin_m = *margin_mm / 1000.0;
    r.presenter = presenter->choice();
    r.monitor = presenter->monitor_index();
    r.window.manual = *schedule == "manual";
    r.window.intro = !*no_intro;
    r.window.target_colour = stimulus::parse_colour(*target_colour, "--target-colour");
    r.window.background = stimulus::parse_colour(*background, "--background");
    const RunResult result = run_session(r);
    print_run_summary(result, std::cout);
    print_seed(r.seed, seed->has_value(), std::cout);
    // The session is kept either way; a device that failed still makes the run fail.
    if (result.exit_code != kExitOk) throw CommandFailed(result.stop_reason, result.exit_code);
  });
}

}  // namespace chaserig::experiments
