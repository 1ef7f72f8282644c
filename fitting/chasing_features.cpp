// Flattening a matched session into the samples compared between sessions.
#include "fitting/chasing_features.hpp"

#include <cmath>

namespace chaserig::fitting {

std::vector<FeatureSample> chasing_features(SessionInput session, const MatchOptions& match) {
  std::vector<FeatureSample> f = {{"duration", "s", {}},       {"peak_speed", "m/s", {}},
                                  {"amplitude", "m", {}},      {"reaction_time", "s", {}},
                                  {"endpoint_error", "m", {}}, {"corrections", "", {}}};
  for (const auto& s : session.submovements) {
    f[0].values.push_back(s.duration_s);
    f[1].values.push_back(s.peak_speed_mps);
    f[2].values.push_back(s.amplitude_m);
  }
  const StimulusMatching m = match_stimuli(session.submovements, session.stimuli, match);
  for (const auto& st : m.stimuli) {
    if (!st.reached()) continue;
    f[3].values.push_back(*st.reaction_time_s());
    const Vec3& e = st.primary->error_m;
    double sq = 0.0;
    for (int axis = 0; axis < m.error_axes; ++axis) sq += e[axis] * e[axis];
    f[4].values.push_back(std::sqrt(sq));
    f[5].values.push_back(st.n_corrective());
  }
  return f;
}

}  // namespace chaserig::fitting
