// A subject's features for the model fit, flattened from one or more sessions' stimulus matching:
// reaction times, and per reach its distance, duration, endpoint error and what followed it.
#pragma once

#include <vector>

#include "fitting/stimulus_matching.hpp"

namespace chaserig::fitting {

struct ReachSample {
  double distance_m = 0.0;  // l, from the previous reach target to the stimulus
  double duration_s = 0.0;
  Vec3 error_m{};  // end - target per axis; SubjectFeatures::error_axes of them carry data
  bool corrective = false;
  // The target was still the one shown when this reach ended, so a miss could be corrected.
  bool correctable = false;
  bool corrected = false;  // a corrective reach to the same stimulus followed it
};

struct SubjectFeatures {
  std::vector<double> reaction_times_s;  // one per reached stimulus
  std::vector<ReachSample> reaches;      // primary and corrective reaches
  int error_axes = 3;
  int n_sessions = 0;
  int n_submovements = 0;
  int n_stimuli = 0;
  int n_reached = 0;

  // Adds another session's features; throws std::runtime_error if its error axes differ.
  void append(const SubjectFeatures& other);
};

SubjectFeatures subject_features(const StimulusMatching& matching);

}  // namespace chaserig::fitting
