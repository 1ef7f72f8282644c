// `chaserig demo`: a 60 s session from the simulated subject with the headless presenter, end to
// end: recorded, fitted, and the recovered subject model printed beside the simulated one.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>

#include "experiments/commands.hpp"
#include "experiments/run_seed.hpp"
#include "experiments/session_fit.hpp"
#include "experiments/session_runner.hpp"
#include "experiments/study_dataset.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace {

// The simulated subject's parameters beside those recovered from its session.
void print_parameter_table(const fitting::ModelParams& truth, const fitting::ModelFit& fit,
                           std::ostream& out) {
  const fitting::ModelParams& got = fit.params;
  const struct {
    const char* name;
    double truth, recovered;
    const char* unit;
  } rows[] = {{"t_reaction", truth.t_reaction_s, got.t_reaction_s, "s"},
              {"reach a", truth.reach_a_s_per_m, got.reach_a_s_per_m, "s/m"},
              {"reach b", truth.reach_b_s, got.reach_b_s, "s"},
              {"eps_reach", truth.eps_reach_s, got.eps_reach_s, "s"},
              {"eps_target h", truth.eps_target_h, got.eps_target_h, ""},
              {"eps_target c", truth.eps_target_c_m, got.eps_target_c_m, "m"},
              {"eps_target d", truth.eps_target_d_m, got.eps_target_d_m, "m"}};
  out << "parameter      simulated  recovered\n";
  for (const auto& r : rows) {
    char line[96];
    std::snprintf(line, sizeof line, "%-13s %10.4f %10.4f  %s\n", r.name, r.truth, r.recovered,
                  r.unit);
    out << line;
  }
  out << "(from " << fit.n_submovements << " submovements of a "
      << "single session; R^2 of "
      << "T_reach " << fit.reach_r2 << ")\n";
  for (const auto& w : fit.warnings) out << "note: " << w << "\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Record a simulated session end to end");
  auto out = std::make_shared<std::string>("chaserig-demo");
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  auto duration = std::make_shared<double>(kDefaultDuration_s);
  cmd->add_option("--out", *out, "Dataset folder")->capture_default_str();
  cmd->add_option("--seed", *seed,
                  "Seed of the schedule and the simulated subject (default: a fresh one)");
  cmd->add_option("--duration", *duration, "Session length, s")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 24 * 3600.0));
  cmd->callback([=] {
    RunRequest r;
    r.device_uri = "sim:?rate=240&noise_mm=0.5";
    r.dataset = *out;
    r.subject = "demo";
    r.session = next_free_session(r.dataset, r.subject);
    r.seed = seed_or_fresh(*seed);
    r.duration_s = *duration;
    std::cout << "chaserig demo: simulated subject, headless presenter, " << *duration << " s\n";
    const RunResult result = run_session(r);
    print_run_summary(result, std::cout);
    print_seed(r.seed, seed->has_value(), std::cout);

    FitRequest fit;
    fit.motion_tsv = result.paths.motion_tsv();
    try {
      const auto fit_json = fit_session(fit);
      const auto fit_file = write_fit_derivative(fit.motion_tsv, fit_json);
      std::cout << "fit       " << fit_file.string() << ": " << fit_json["submovements"].size()
                << " submovements, E_normalized " << fit_json["e_normalized"].get<double>() << "\n";
      const auto model = fit_model_files({fit_file});
      auto model_file = fit_file;
      model_file.replace_filename(result.paths.prefix() + "_model.json");
      nlohmann::json model_json = fitting::model_fit_to_json(model);
      model_json["sources"] = {std::filesystem::absolute(fit_file).lexically_normal().string()};
      write_json_atomically(model_file, model_json);
      std::cout << "model     " << model_file.string() << "\n\n";
      print_parameter_table(fitting::ModelParams{}, model, std::cout);
    } catch (const std::runtime_error& e) {
      // A short demo may hold too few reaches for a model; the recording itself is complete.
      std::cout << "model     not fitted: " << e.what() << "\n";
    }
    std::cout << "\ndataset   " << std::filesystem::absolute(r.dataset).string() << "\n";
  });
}

}  // namespace chaserig::experiments
