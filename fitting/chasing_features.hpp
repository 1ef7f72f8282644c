// The features two chasing sessions are compared by: per submovement its duration, peak speed
// and amplitude; per reached target the reaction time, endpoint error and corrections.
#pragma once

#include <string>
#include <vector>

#include "fitting/model_fit.hpp"

namespace chaserig::fitting {

struct FeatureSample {
  std::string name;  // duration, peak_speed, amplitude, reaction_time, endpoint_error, corrections
  std::string unit;  // "s", "m/s", "m", "" (a count)
  std::vector<double> values;
};

// In this order:
// - duration, peak_speed, amplitude: of every fitted submovement;
// - reaction_time: primary reach onset minus target onset, per reached target;
// - endpoint_error: |end - target| of the primary reach (what eps_target draws), per reached
//   target, over the matching's error axes;
// - corrections: corrective reaches per reached target (MatchedReach groups a curved or split
//   reach's pulses into one, so this is submovements per target minus 1 less those via points).
// The session is matched on its own (match_stimuli with `match`).
std::vector<FeatureSample> chasing_features(SessionInput session, const MatchOptions& match = {});

}  // namespace chaserig::fitting
