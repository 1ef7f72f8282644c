// The windowed greedy fit of one preprocessed segment: pulses seeded where the residual is
// largest, refined jointly (pulse_fit), grown, re-tried where they overlap, committed in order.
#pragma once

#include <vector>

#include "fitting/decompose.hpp"

namespace chaserig::fitting {

struct FitPulse {
  double onset_s = 0.0;
  double duration_s = 0.0;
  double speed_area_m = 0.0;  // the bell's area in the speed fit (the paper's A_n)
  Vec3 displacement_m{};
};

struct SegmentFit {
  std::vector<FitPulse> pulses;
  double error = 0.0;  // E of eq. 6 (integral of the squared error), this segment
  // Pulses of which less than kMinSeenFraction lies inside the recording: they explain its first
  // or last samples (and count in the error) but their size is unknown, so they are not reported.
  std::vector<FitPulse> truncated;
  int oversized_dropped = 0;  // pulses dropped for being larger than the movement around them
  int oversized_kept = 0;     // windows that cannot be fitted to the threshold without one
};

// Fits one segment. `velocity_stride` is the velocity fits' grid step in samples
// (velocity_fit_stride), `peak_speed` the session's (E_normalized's scale), `min_gain` the drop in
// squared error a new pulse must give, `sigma` the segment's position noise and `noise_var` the
// variance it puts on the velocity.
SegmentFit fit_segment(const Segment& seg, const DecomposeOptions& o, std::size_t velocity_stride,
                       double peak_speed, double min_gain, double sigma, double noise_var);

}  // namespace chaserig::fitting
