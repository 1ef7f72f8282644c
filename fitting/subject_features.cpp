// Flattening a stimulus matching into the samples the model fit regresses on; appending sessions.
// A reach is correctable when no newer stimulus was shown before it ended (the model's rule).
#include "fitting/subject_features.hpp"

#include <stdexcept>
#include <string>

namespace chaserig::fitting {

void SubjectFeatures::append(const SubjectFeatures& other) {
  if (n_sessions > 0 && other.n_sessions > 0 && other.error_axes != error_axes) {
    throw std::runtime_error("subject features: sessions compare endpoints in " +
                             std::to_string(error_axes) + " and " +
                             std::to_string(other.error_axes) + " axes; use one TargetDepth");
  }
  if (n_sessions == 0) error_axes = other.error_axes;
  reaction_times_s.insert(reaction_times_s.end(), other.reaction_times_s.begin(),
                          other.reaction_times_s.end());
  reaches.insert(reaches.end(), other.reaches.begin(), other.reaches.end());
  n_sessions += other.n_sessions;
  n_submovements += other.n_submovements;
  n_stimuli += other.n_stimuli;
  n_reached += other.n_reached;
}

SubjectFeatures subject_features(const StimulusMatching& matching) {
  SubjectFeatures f;
  f.error_axes = matching.error_axes;
  f.n_sessions = 1;
  f.n_submovements = matching.n_submovements;
  f.n_stimuli = static_cast<int>(matching.stimuli.size());
  for (std::size_t k = 0; k < matching.stimuli.size(); ++k) {
    const StimulusMatch& s = matching.stimuli[k];
    if (!s.primary) continue;
    ++f.n_reached;
    f.reaction_times_s.push_back(*s.reaction_time_s());
    const bool last = k + 1 == matching.stimuli.size();
    const double next_onset_s = last ? 1e300 : matching.stimuli[k + 1].onset_s;
    auto add = [&](const MatchedReach& r, bool corrective, bool corrected) {
      ReachSample x;
      x.distance_m = r.distance_m;
      x.duration_s = r.duration_s();
      x.error_m = r.error_m;
      x.corrective = corrective;
      x.correctable = next_onset_s > r.end_s;
      x.corrected = corrected;
      f.reaches.push_back(x);
    };
    add(*s.primary, false, !s.corrections.empty());
    for (std::size_t c = 0; c < s.corrections.size(); ++c) {
      add(s.corrections[c], true, c + 1 < s.corrections.size());
    }
  }
  return f;
}

}  // namespace chaserig::fitting
