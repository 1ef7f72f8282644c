// Still-window averaging for live point capture: while the operator holds the fingertip on a
// target, the rig accepts the point once the last `window_s` of samples stayed within a small ball.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "fitting/core/vec3.hpp"

namespace chaserig::calibration {

struct TimedPoint {
  int64_t time_ns = 0;  // rig clock
  Vec3 position_m;      // NaN components mark a lost sample
};

struct StillWindowOptions {
  double window_s = 0.5;       // how long the point must be held
  double max_spread_mm = 2.0;  // every sample within this distance of the window's mean
  int min_samples = 10;
};

struct StillPoint {
  Vec3 mean_m;
  double spread_mm = 0.0;  // the largest distance of a window sample from the mean
  int samples = 0;
};

// The mean of the samples in the trailing window (from the last sample's time back window_s),
// or nothing while that window is too short, too sparse, holds a lost sample or is not still.
// Samples must be in time order.
std::optional<StillPoint> still_average(std::span<const TimedPoint> samples,
                                        const StillWindowOptions& options = {});

}  // namespace chaserig::calibration
