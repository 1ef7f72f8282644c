// `chaserig generate`: a reproduced session from a subject model, under a recorded schedule
// (--events) or a new seeded one (--seed, --duration), written like a recording.
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/run_seed.hpp"
#include "experiments/session_generate.hpp"

namespace chaserig::experiments {

void add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Generate a reproduced session from a subject model (chaserig model fit)");
  auto req = std::make_shared<GenerateRequest>();
  auto events = std::make_shared<std::string>();
  auto seed = std::make_shared<std::uint64_t>(0);
  auto duration = std::make_shared<double>(0.0);
  cmd->add_option("--model", req->model_json, "MODEL_JSON (chaserig model fit writes one)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* ev = cmd->add_option("--events", *events,
                             "A recording's _events.tsv: reproduce under its schedule")
                 ->check(CLI::ExistingFile);
  auto* sd = cmd->add_option("--seed", *seed,
                             "Seed of the subject (and of the schedule without --events); "
                             "default: a fresh one");
  auto* du = cmd->add_option("--duration", *duration, "Length of a new random schedule, s")
                 ->check(CLI::Range(0.001, 7 * 24 * 3600.0));
  ev->excludes(du);
  cmd->add_option("--out", req->dataset, "Dataset folder (created if missing)")->required();
  cmd->add_option("--subject", req->subject, "Subject label (letters and digits)")->required();
  cmd->add_option("--session", req->session, "Session label (letters and digits)")->required();
  cmd->add_option("--rate", req->rate_hz, "Sampling rate, Hz")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--noise-mm", req->noise_mm, "Sensor noise per axis (sd), mm")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->callback([=] {
    if (!ev->empty()) req->events_tsv = *events;
    if (!sd->empty()) req->seed = *seed;
    if (!du->empty()) req->duration_s = *duration;
    if (ev->empty() && (sd->empty() || du->empty())) {
      throw CLI::ValidationError("generate", "give --events EVENTS_TSV, or --seed N --duration S");
    }
    const GenerateResult r = generate_session(*req);
    print_run_summary(r.run, std::cout);
    print_seed(r.seed, req->seed.has_value(), std::cout);
    if (r.run.exit_code != 0) {
      throw CommandFailed("generate: " + r.run.stop_reason, r.run.exit_code);
    }
  });
}

}  // namespace chaserig::experiments
