// The miss distance beyond which the subject corrects a reach, from which correctable reaches
// were followed by a correction: the model corrects a reach ending farther than the threshold.
#pragma once

#include <optional>
#include <vector>

namespace chaserig::fitting {

struct MissOutcome {
  double miss_m = 0.0;  // |end - target| of a reach whose target was still shown when it ended
  bool corrected = false;
};

// The threshold misclassifying the fewest reaches (corrected with a miss below it, or not corrected
// with a miss above it), placed midway between the misses around it. None without at least one
// reach of each outcome.
std::optional<double> fit_correction_threshold(std::vector<MissOutcome> outcomes);

}  // namespace chaserig::fitting
