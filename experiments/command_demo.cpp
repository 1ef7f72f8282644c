// `chaserig demo`: a 60 s session from the simulated subject with the headless presenter, end to
// end, printing where everything went and a short summary.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/session_runner.hpp"

namespace chaserig::experiments {

namespace {

// The first session label not yet recorded for the demo subject, so demo can be rerun.
std::string next_free_session(const std::filesystem::path& dataset, const std::string& subject) {
  for (int i = 1;; ++i) {
    char label[16];
    std::snprintf(label, sizeof label, "%02d", i);
    if (!std::filesystem::exists(dataset / ("sub-" + subject) / (std::string("ses-") + label))) {
      return label;
    }
  }
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Record a simulated session end to end");
  auto out = std::make_shared<std::string>("chaserig-demo");
  auto seed = std::make_shared<std::uint64_t>(7);
  auto duration = std::make_shared<double>(kDefaultDuration_s);
  cmd->add_option("--out", *out, "Dataset folder")->capture_default_str();
  cmd->add_option("--seed", *seed, "Seed of the schedule and the simulated subject")
      ->capture_default_str();
  cmd->add_option("--duration", *duration, "Session length, s")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 24 * 3600.0));
  cmd->callback([=] {
    RunRequest r;
    r.device_uri = "sim:?rate=240&noise_mm=0.5";
    r.dataset = *out;
    r.subject = "demo";
    r.session = next_free_session(r.dataset, r.subject);
    r.seed = *seed;
    r.duration_s = *duration;
    std::cout << "chaserig demo: simulated subject, headless presenter, " << *duration
              << " s, seed " << *seed << "\n";
    const RunResult result = run_session(r);
    print_run_summary(result, std::cout);
    std::cout << "dataset   " << std::filesystem::absolute(r.dataset).string() << "\n";
  });
}

}  // namespace chaserig::experiments
