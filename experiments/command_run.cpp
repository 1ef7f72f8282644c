// `chaserig run`: record one session from a device into a Motion-BIDS dataset.
#include <CLI/CLI.hpp>
#include <cctype>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/session_runner.hpp"

namespace chaserig::experiments {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Record a chasing session from a device");
  auto req = std::make_shared<RunRequest>();
  auto duration = std::make_shared<double>(0.0);
  auto jumps = std::make_shared<int>(0);
  auto display = std::make_shared<std::string>();
  auto margin_mm = std::make_shared<double>(50.0);
  cmd->add_option("--device", req->device_uri, "Device URI (see chaserig devices)")->required();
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
  cmd->add_option("--session", req->session, "Session label (letters and digits)")
      ->required()
      ->check(label);
  auto* dur = cmd->add_option("--duration", *duration, "Session length, s (default 60)")
                  ->check(CLI::Range(0.001, 7 * 24 * 3600.0));
  auto* jmp = cmd->add_option("--jumps", *jumps, "Number of targets to show")
                  ->check(CLI::Range(1, 10'000'000));
  dur->excludes(jmp);
  cmd->add_option("--seed", req->seed, "Seed of the schedule and of a simulated subject");
  cmd->add_option("--display", *display, "Display geometry JSON (default: 40-inch 1920x1080)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--min-interval", req->schedule.min_interval_s, "Shortest jump interval, s")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--max-interval", req->schedule.max_interval_s, "Longest jump interval, s")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--margin-mm", *margin_mm, "Target margin from the display edges, mm")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_flag("--realtime", req->realtime, "Follow real time even with sim: or replay:");
  cmd->callback([=] {
    RunRequest r = *req;
    if (*duration > 0) r.duration_s = *duration;
    if (*jumps > 0) r.jumps = *jumps;
    if (!display->empty()) r.display_file = *display;
    r.schedule.margin_m = *margin_mm / 1000.0;
    const RunResult result = run_session(r);
    print_run_summary(result, std::cout);
    if (result.exit_code != 0) {
      std::cerr << "chaserig: error: " << result.stop_reason << "\n";
      set_exit_code(result.exit_code);
    }
  });
}

}  // namespace chaserig::experiments
