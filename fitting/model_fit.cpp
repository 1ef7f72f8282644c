// The model fit: the reaction-time median, the reach law, the endpoint jitter and the correction
// threshold from pooled features, each bounded, with a warning where the data could not decide.
#include "fitting/model_fit.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/core/statistics.hpp"
#include "fitting/correction_threshold_fit.hpp"

namespace chaserig::fitting {

ModelFit fit_model(const SubjectFeatures& features, const FitOptions& options) {
  ModelFit fit;
  fit.n_submovements = features.n_submovements;
  fit.n_sessions = features.n_sessions;
  fit.n_stimuli = features.n_stimuli;
  fit.n_reached = features.n_reached;
  if (features.reaction_times_s.empty()) {
    throw std::runtime_error("model fit: no stimulus was reached by a submovement (of " +
                             std::to_string(features.n_stimuli) + " stimuli, " +
                             std::to_string(features.n_submovements) + " submovements)");
  }
  fit.params.t_reaction_s = std::clamp(median(features.reaction_times_s), 0.0, 2.0);

  std::vector<double> distance_m, duration_s;
  std::vector<EndpointSample> endpoints;
  std::vector<MissOutcome> misses;
  for (const ReachSample& r : features.reaches) {
    if (r.corrective) {
      ++fit.n_corrective;
    } else {
      distance_m.push_back(r.distance_m);
      duration_s.push_back(r.duration_s);
    }
    endpoints.push_back({r.distance_m, r.error_m});
    if (r.correctable) {
      Vec3 e = r.error_m;
      if (features.error_axes < 3) e[2] = 0.0;
      misses.push_back({norm(e), r.corrected});
    }
  }

  const ReachLawFit law = fit_reach_law(distance_m, duration_s, options.reach);
  fit.params.reach_a_s_per_m = law.a_s_per_m;
  fit.params.reach_b_s = law.b_s;
  fit.params.eps_reach_s = law.eps_reach_s;
  fit.reach_r2 = law.r2;
  fit.n_primary_reaches = law.n_used;
  fit.n_reach_outliers = law.n_outliers;
  if (law.a_s_per_m == 0.0 || law.b_s == 0.0) {
    fit.warnings.push_back(
        "T_reach: the unbounded fit had a negative slope or intercept; it was "
        "refitted with that term fixed at 0");
  }

  TargetJitterOptions target = options.target;
  target.error_axes = features.error_axes;
  const TargetJitterFit jitter = fit_target_jitter(endpoints, target);
  fit.params.eps_target_h = jitter.h;
  fit.params.eps_target_c_m = jitter.c_m;
  fit.params.eps_target_d_m = jitter.d_m;
  fit.eps_target_piecewise = jitter.piecewise;
  fit.n_endpoint_reaches = jitter.n_used;
  if (!jitter.piecewise) {
    fit.warnings.push_back("eps_target: too few reaches to place d (" +
                           std::to_string(jitter.n_used) +
                           "); fitted a constant c with d at the nearest reach and h = c / d");
  }

  if (const auto threshold = fit_correction_threshold(std::move(misses))) {
    fit.params.correction_threshold_m = std::min(*threshold, 1.0);
  } else {
    fit.warnings.push_back(
        "correction_threshold: no correctable reach was, or every one was, corrected; kept the "
        "default");
  }
  return fit;
}

SubjectFeatures pooled_features(const std::vector<SessionInput>& sessions,
                                const MatchOptions& match) {
  SubjectFeatures pooled;
  for (const SessionInput& s : sessions) {
    std::vector<Submovement> subs = s.submovements;
    pooled.append(subject_features(match_stimuli(subs, s.stimuli, match)));
  }
  return pooled;
}

FitOptions with_standard_errors(const std::vector<SessionInput>& sessions, FitOptions options) {
  if (!options.use_standard_errors || options.reach.duration_noise_s > 0.0) return options;
  // The median, not the RMS: a few ill-determined pulses (a pulse cut by a gap, a cancelling
  // pair) carry standard errors of a second or more, and their square would swamp eps_reach.
  std::vector<double> se;
  for (const SessionInput& s : sessions) {
    for (const Submovement& m : s.submovements) {
      if (!m.se || m.amplitude_m < 0.01 || !std::isfinite(m.se->duration_s)) continue;
      se.push_back(m.se->duration_s);
    }
  }
  if (!se.empty()) {
    const auto mid = se.begin() + static_cast<std::ptrdiff_t>(se.size() / 2);
    std::nth_element(se.begin(), mid, se.end());
    options.reach.duration_noise_s = *mid;
  }
  return options;
}

ModelFit fit_model(const std::vector<SessionInput>& sessions, const MatchOptions& match,
                   const FitOptions& options) {
  return fit_model(pooled_features(sessions, match), with_standard_errors(sessions, options));
}

nlohmann::json model_fit_to_json(const ModelFit& fit) {
  nlohmann::json j = model_to_json(fit.params);
  j["reach"]["r2"] = fit.reach_r2;
  j["n_submovements"] = fit.n_submovements;
  return j;
}

}  // namespace chaserig::fitting
