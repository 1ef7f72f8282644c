// Bootstrap confidence intervals of every model parameter: the model refitted to features
// resampled with replacement, seeded, so the same call gives the same intervals.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fitting/model_fit.hpp"

namespace chaserig::fitting {

struct ParameterInterval {
  std::string name;              // as in the model JSON: "reach.a", "eps_target.h", ...
  double estimate = 0.0;         // of the full data
  double low = 0.0, high = 0.0;  // percentile interval of the replicates
  double se = 0.0;               // standard deviation of the replicates
};

struct ModelBootstrap {
  int replicates = 0;  // asked for
  int failed = 0;      // replicates whose fit threw (too few reaches drawn), left out
  std::uint64_t seed = 0;
  double level = 0.95;
  std::vector<ParameterInterval> parameters;
};

// Replicate b resamples, with Rng(seed + b), the reaction times and the reaches (primary and
// corrective, each with its endpoint and correction outcome) with replacement, and refits.
// Throws std::invalid_argument for replicates < 2 or level outside (0, 1), and what fit_model
// throws for the full data.
ModelBootstrap bootstrap_model(const SubjectFeatures& features, const FitOptions& options,
                               int replicates, std::uint64_t seed, double level = 0.95);

// {"replicates", "failed", "seed", "level", "parameters": {NAME: {"estimate", "low", "high",
// "se"}}}
nlohmann::json model_bootstrap_to_json(const ModelBootstrap& b);

}  // namespace chaserig::fitting
