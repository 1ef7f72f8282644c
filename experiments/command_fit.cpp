// `chaserig fit` (a session or a dataset into submovements, targets and stimulus features) and
// `chaserig model fit` (FIT_JSON files into the subject's generative model).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/commands.hpp"
#include "experiments/session_fit.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/fit_file.hpp"
#include "fitting/model_bootstrap.hpp"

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
    double threshold = -1, velocity_fit_rate_hz = fitting::DecomposeOptions{}.velocity_fit_rate_hz;
    bool allow_capture_frame = false, no_overlap_moves = false;
    std::string shard;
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
  cmd->add_option("--out", a->out,
                  "FIT_JSON to write (default: the dataset's "
                  "derivatives/chaserig-fit/sub-ID/ses-ID/..._fit.json)");
  cmd->add_flag("--allow-capture-frame", a->allow_capture_frame,
                "Fit positions in a device's capture frame anyway (warned), instead of refusing");
  cmd->add_flag("--no-overlap-moves", a->no_overlap_moves,
                "Skip re-trying overlapping pulses (README: Overlapping reaches): about half the "
                "CPU, at the worst-seed accuracy of the plain greedy fit");
  cmd->add_option("--velocity-fit-rate", a->velocity_fit_rate_hz,
                  "Hz: the velocity fits run on every m-th sample, m = rate / HZ rounded down "
                  "(default 80; 0: every sample; README: Start-up and speed)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--shard", a->shard,
                  "K/N: fit only the K-th of N disjoint slices of the dataset's sessions "
                  "(1 <= K <= N; e.g. one Slurm array task each)")
      ->check([](const std::string& text) {
        if (parse_dataset_shard(text)) return std::string();
        std::string why = "expected K/N with whole numbers 1 <= K <= N (e.g. 3/10), not '";
        why += text;
        why += "'";
        return why;
      });
  cmd->callback([a] {
    fitting::DecomposeOptions o;
    o.method = a->method == "paper" ? fitting::Method::Paper : fitting::Method::Vector;
    if (a->threshold >= 0) o.threshold = a->threshold;
    o.refit_overlaps = !a->no_overlap_moves;
    o.velocity_fit_rate_hz = a->velocity_fit_rate_hz;
    if (fs::is_directory(a->input)) {
      const DatasetShard shard = a->shard.empty() ? DatasetShard{} : *parse_dataset_shard(a->shard);
      auto progress = Progress::on_stderr("fit", "sessions");
      const auto r = fit_dataset(a->input, o, a->allow_capture_frame, shard, &progress);
      if (!a->shard.empty()) {
        std::cout << "shard     " << a->shard << ": " << r.written.size() + r.failures.size()
                  << " of the dataset's " << r.dataset_sessions << " sessions\n";
      }
      for (const auto& w : r.written) std::cout << "fit       " << w.string() << "\n";
      for (const auto& w : r.warnings) std::cerr << "chaserig: warning: " << w << "\n";
      for (const auto& f : r.failures) std::cerr << "chaserig: error: " << f << "\n";
      if (!r.failures.empty()) {
        throw CommandFailed(std::to_string(r.failures.size()) + " of " +
                                std::to_string(r.failures.size() + r.written.size()) +
                                " sessions not fitted (the others were written)",
                            kExitInput);
      }
      return;
    }
    if (!a->shard.empty()) {
      std::string why = "--shard slices a dataset's sessions: give a dataset folder, not ";
      why += a->input;
      throw CommandFailed(why, kExitUsage);
    }
    FitRequest req;
    req.motion_tsv = a->input;
    if (!a->events.empty()) req.events_tsv = a->events;
    req.options = o;
    req.allow_capture_frame = a->allow_capture_frame;
    const auto fit = fit_session(req);
    fs::path out = a->out;
    if (out.empty()) {
      out = write_fit_derivative(req.motion_tsv, fit);
    } else {
      if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
      write_json_atomically(out, fit);
    }
    for (const auto& w : fit["warnings"])
      std::cerr << "chaserig: warning: " << w.get<std::string>() << "\n";
    std::cout << "fit       " << out.string() << ": " << fit["submovements"].size()
              << " submovements, " << fit["stimuli"].size() << " stimuli, E_normalized "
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
  auto allow_capture_frame = std::make_shared<bool>(false);
  fit->add_flag("--allow-capture-frame", *allow_capture_frame,
                "Use fits of capture-frame positions anyway (warned), instead of refusing");
  auto bootstrap = std::make_shared<int>(0);
  auto seed = std::make_shared<std::uint64_t>(1);
  fit->add_option("--bootstrap", *bootstrap,
                  "Replicates for 95 % confidence intervals of every parameter (MODEL_JSON "
                  "\"bootstrap\"; 0 = none)")
      ->check(CLI::Range(0, 100000));
  fit->add_option("--seed", *seed, "Seed of the bootstrap's resampling (default 1)");
  fit->callback([files, out, allow_capture_frame, bootstrap, seed] {
    const std::vector<fs::path> paths(files->begin(), files->end());
    const auto model = fit_model_files(paths, *allow_capture_frame);
    nlohmann::json j = fitting::model_fit_to_json(model);
    // What the model was fitted from, so a session generated from it can name its source.
    for (const auto& p : paths) {
      j["sources"].push_back(fs::absolute(p).lexically_normal().string());
    }
    if (*bootstrap == 1) throw InputError("--bootstrap: need at least 2 replicates");
    if (*bootstrap > 0) {
      // The files were checked by fit_model_files; the bootstrap resamples their pooled features.
      std::vector<fitting::SessionInput> sessions;
      for (const auto& p : paths) {
        sessions.push_back(fitting::session_from_fit_json(read_json_file(p), p.string()));
      }
      const auto b =
          fitting::bootstrap_model(fitting::pooled_features(sessions),
                                   fitting::with_standard_errors(sessions, {}), *bootstrap, *seed);
      j["bootstrap"] = fitting::model_bootstrap_to_json(b);
      for (const auto& p : b.parameters) {
        std::cout << "  " << p.name << " " << p.estimate << " [" << p.low << ", " << p.high
                  << "] (95 %, " << b.replicates - b.failed << " replicates)\n";
      }
    }
    write_json_atomically(*out, j);
    std::cout << "model     " << *out << "\n";
    print_model(model, std::cout);
  });
}

}  // namespace chaserig::experiments
