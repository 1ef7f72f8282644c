// The nonparametric bootstrap of the model fit: resample, refit, take percentiles per parameter.
#include "fitting/model_bootstrap.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/core/random.hpp"
#include "fitting/core/statistics.hpp"

namespace chaserig::fitting {
namespace {

std::vector<std::pair<std::string, double>> named(const ModelParams& p) {
  return {{"t_reaction", p.t_reaction_s},     {"reach.a", p.reach_a_s_per_m},
          {"reach.b", p.reach_b_s},           {"eps_reach", p.eps_reach_s},
          {"eps_target.h", p.eps_target_h},   {"eps_target.c", p.eps_target_c_m},
          {"eps_target.d", p.eps_target_d_m}, {"correction_threshold", p.correction_threshold_m}};
}

template <typename T>
std::vector<T> resample(const std::vector<T>& v, Rng& rng) {
  std::vector<T> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(
        v[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(v.size()) - 1))]);
  }
  return out;
}

}  // namespace

ModelBootstrap bootstrap_model(const SubjectFeatures& features, const FitOptions& options,
                               int replicates, std::uint64_t seed, double level) {
  if (replicates < 2 || !(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("bootstrap: need at least 2 replicates and a level in (0, 1)");
  }
  ModelBootstrap out;
  out.replicates = replicates;
  out.seed = seed;
  out.level = level;
  const auto full = named(fit_model(features, options).params);
  std::vector<std::vector<double>> draws(full.size());
  for (int b = 0; b < replicates; ++b) {
    Rng rng(seed + static_cast<std::uint64_t>(b));
    SubjectFeatures f = features;
    f.reaction_times_s = resample(features.reaction_times_s, rng);
    f.reaches = resample(features.reaches, rng);
    try {
      const auto p = named(fit_model(f, options).params);
      for (std::size_t k = 0; k < p.size(); ++k) draws[k].push_back(p[k].second);
    } catch (const std::runtime_error&) {
      ++out.failed;
    }
  }
  if (draws[0].size() < 2) {
    throw std::runtime_error("bootstrap: fewer than 2 of " + std::to_string(replicates) +
                             " replicates could be fitted");
  }
  const double tail = 50.0 * (1.0 - level);
  for (std::size_t k = 0; k < full.size(); ++k) {
    const std::vector<double>& d = draws[k];
    double mean = 0.0, var = 0.0;
    for (double x : d) mean += x / static_cast<double>(d.size());
    for (double x : d) var += (x - mean) * (x - mean) / static_cast<double>(d.size() - 1);
    out.parameters.push_back({full[k].first, full[k].second, percentile(d, tail),
                              percentile(d, 100.0 - tail), std::sqrt(var)});
  }
  return out;
}

nlohmann::json model_bootstrap_to_json(const ModelBootstrap& b) {
  nlohmann::json params = nlohmann::json::object();
  for (const ParameterInterval& p : b.parameters) {
    params[p.name] = {{"estimate", p.estimate}, {"low", p.low}, {"high", p.high}, {"se", p.se}};
  }
  return {{"replicates", b.replicates},
          {"failed", b.failed},
          {"seed", b.seed},
          {"level", b.level},
          {"parameters", params}};
}

}  // namespace chaserig::fitting
