// A practical ceiling for the decomposition benchmarks: each true submovement refitted to the raw
// positions by maximum likelihood, started at the truth, its neighbours' timings held there.
#pragma once

#include <vector>

#include "fitting/preprocess.hpp"
#include "fitting/submovement.hpp"

namespace chaserig::fitting::testing {

// For each submovement of `truth` (onset order): the positions of `raw` over its span widened by
// `margin_s` on each side are fitted by minimum-jerk steps of every true submovement that reaches
// into them plus a start position. Only the timings of the submovements overlapping its span move
// (displacements are all re-solved), so what one submovement gets does not depend on a search:
// the fit a decomposition that found the right pulses and the right basin would end in. The
// result holds the refitted onset, duration and displacement of each; what the data allow.
std::vector<Submovement> truth_started_fit(const RawTrajectory& raw,
                                           const std::vector<Submovement>& truth,
                                           double margin_s = 1.2);

}  // namespace chaserig::fitting::testing
