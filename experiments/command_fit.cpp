// `chaserig fit` (a session or a dataset into submovements, targets and stimulus features) and
// `chaserig model fit` (FIT_JSON files into the subject's generative model).
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/session_fit.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

void print_model(const fitting::ModelFit& fit, std::ostream& out) {
  const auto& p = fit.params;
  out << "t_reaction " << p.t_reaction_s << " s, a " << p.reach_a_s_per_m << " s/m, b "
      << p.reach_b_s << " s (R^2 " << fit.reach_r2 << "), eps_reach " << p.eps_reach_s
      << " s, eps_target h " << p.eps_target_h << " c " << p.eps_target_c_m << " m d "
      << p.eps_target_d_m << " m, from " << fit.n_submovements << " submovements\n";
  for (const auto& w : fit.warnings) std::cerr << "chaserig: warning: " << w << "\n";
}

void add_fit_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("fit", "Decompose a session (or every session of a dataset)");
  struct Args {
    std::string input, events, method = "vector", out;
    double threshold = -1;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("MOTION_TSV", a->input, "A session's _motion.tsv, or a dataset folder")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--events", a->events, "Events file (default: the session's _events.tsv)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--method", a->method, "vector (default) or paper")
      ->check(CLI::IsMember({"vector", "paper"}));
  cmd->add_option("--threshold", a->threshold, "E_normalized at which a fit stops adding pulses")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--out", a->out, "FIT_JSON to write (a dataset goes into its derivatives)");
  cmd->callback([a] {
    fitting::DecomposeOptions o;
    o.method = a->method == "paper" ? fitting::Method::Paper : fitting::Method::Vector;
    if (a->threshold >= 0) o.threshold = a->threshold;
    if (fs::is_directory(a->input)) {
      const auto r = fit_dataset(a->input, o);
      for (const auto& w : r.written) std::cout << "fit       " << w.string() << "\n";
      for (const auto& f : r.failures) std::cerr << "chaserig: error: " << f << "\n";
      if (!r.failures.empty()) set_exit_code(kExitInput);
      return;
    }
    if (a->out.empty())
      throw CommandFailed("fit: --out FIT_JSON is required for one session", kExitUsage);
    FitRequest req;
    req.motion_tsv = a->input;
    if (!a->events.empty()) req.events_tsv = a->events;
    req.options = o;
    const auto fit = fit_session(req);
    if (!fs::path(a->out).parent_path().empty())
      fs::create_directories(fs::path(a->out).parent_path());
    write_json_atomically(a->out, fit);
    for (const auto& w : fit["warnings"])
      std::cerr << "chaserig: warning: " << w.get<std::string>() << "\n";
    std::cout << "fit       " << a->out << ": " << fit["submovements"].size() << " submovements, "
              << fit["stimuli"].size() << " stimuli, E_normalized "
              << fit["e_normalized"].get<double>() << " (threshold "
              << fit["threshold"].get<double>() << ")\n";
  });
}

void add_model_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("model", "Subject models");
  cmd->require_subcommand(1);
  auto* fit = cmd->add_subcommand("fit", "Fit the generative model to FIT_JSON files");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  fit->add_option("FIT_JSON", *files, "Fits from chaserig fit")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--out", *out, "MODEL_JSON to write")->required();
  fit->callback([files, out] {
    const std::vector<fs::path> paths(files->begin(), files->end());
    const auto model = fit_model_files(paths);
    write_json_atomically(*out, fitting::model_fit_to_json(model));
    std::cout << "model     " << *out << "\n";
    print_model(model, std::cout);
  });
}

}  // namespace chaserig::experiments
