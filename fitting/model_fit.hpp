// The paper's model fit (section 4.1): from matched sessions to ModelParams and the quality of the
// fit, written as the model JSON that `sim:` reads plus "reach": {"r2"} and "n_submovements".
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fitting/model_params.hpp"
#include "fitting/reach_law_fit.hpp"
#include "fitting/stimulus.hpp"
#include "fitting/stimulus_matching.hpp"
#include "fitting/subject_features.hpp"
#include "fitting/submovement.hpp"
#include "fitting/target_jitter_fit.hpp"

namespace chaserig::fitting {

struct FitOptions {
  ReachLawOptions reach;       // duration noise, outlier trimming, minimum primary reaches
  TargetJitterOptions target;  // endpoint noise, split search (error_axes comes from the data)
  // Sessions whose submovements carry standard errors (FIT_JSON "se") set the decomposition's
  // duration noise, which eps_reach must not count as the subject's, to the median duration
  // error of their submovements of at least 1 cm, unless reach.duration_noise_s is given.
  bool use_standard_errors = true;
};

struct ModelFit {
  ModelParams params;
  double reach_r2 = 0.0;  // of T_reach = a l + b over the primary reaches used
  int n_submovements = 0;
  int n_sessions = 0;
  int n_stimuli = 0;
  int n_reached = 0;
  int n_primary_reaches = 0;  // used in the T_reach fit (after outliers)
  int n_reach_outliers = 0;
  int n_corrective = 0;
  int n_endpoint_reaches = 0;  // used in the eps_target fit (after outliers)
  bool eps_target_piecewise = false;
  std::vector<std::string> warnings;  // parameters kept at defaults or bounded, and why
};

// Fits every parameter from the features:
// - t_reaction: median reaction time of the reached stimuli, bounded to [0, 2] s;
// - a, b, eps_reach, r2: fit_reach_law over the primary reaches (reach_law_fit.hpp);
// - h, c, d: fit_target_jitter over the endpoint errors of primary and corrective reaches
//   (corrections give the near-distance data that places d and fixes h);
// - correction_threshold: fit_correction_threshold over the correctable reaches, or the default
//   with a warning when every such reach was, or none was, corrected.
// Throws std::runtime_error naming the problem when there are too few reaches to fit.
ModelFit fit_model(const SubjectFeatures& features, const FitOptions& options = {});

// One recorded session: its submovements (sorted by onset) and its stimuli (sorted by onset).
struct SessionInput {
  std::vector<Submovement> submovements;
  std::vector<Stimulus> stimuli;
};

// `options` with reach.duration_noise_s from the sessions' standard errors (see FitOptions).
FitOptions with_standard_errors(const std::vector<SessionInput>& sessions, FitOptions options);

// Matches each session on its own (its own hover height) and pools the features.
SubjectFeatures pooled_features(const std::vector<SessionInput>& sessions,
                                const MatchOptions& match = {});
ModelFit fit_model(const std::vector<SessionInput>& sessions, const MatchOptions& match = {},
                   const FitOptions& options = {});

// model_to_json(fit.params) with "r2" added to "reach", and "n_submovements".
nlohmann::json model_fit_to_json(const ModelFit& fit);

}  // namespace chaserig::fitting
