// Slow drift of a preprocessed segment (a tracker's origin wandering, a marker sliding on the
// finger): found where the hand is still and removed (see PreprocessOptions::drift_m).
#pragma once

#include "fitting/preprocess.hpp"

namespace chaserig::fitting {

// Removes the drift found in a segment from its positions, velocities and speeds; returns the
// largest distance it carried the positions from where they were at the segment's start, or 0
// for none (nothing is changed then).
double remove_drift(Segment& segment, const PreprocessOptions& options);

}  // namespace chaserig::fitting
