// The stimulus schedule: when and where the target jumps. A seeded generator draws intervals
// uniformly in [min, max] s and positions uniformly over the active area minus a margin.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "calibration/display_geometry.hpp"

namespace chaserig::stimulus {

struct ScheduledTarget {
  int index = 0;
  double onset_s = 0.0;     // from session start
  double duration_s = 0.0;  // until the next jump (or the session end)
  double x_m = 0.0, y_m = 0.0;
};

struct ScheduleOptions {
  double min_interval_s = 0.1;
  double max_interval_s = 1.6;
  double margin_m = 0.05;  // kept clear at every edge of the active area
  std::uint64_t seed = 1;
};

// Exactly one of `jumps` (targets shown) or `duration_s` (the last target is cut at it).
// Throws std::invalid_argument for inconsistent options (min > max, margin too large...).
std::vector<ScheduledTarget> generate_schedule(const ScheduleOptions& options,
                                               const calibration::DisplayGeometry& display,
                                               std::optional<int> jumps,
                                               std::optional<double> duration_s);

double schedule_end_s(const std::vector<ScheduledTarget>& schedule);

}  // namespace chaserig::stimulus
