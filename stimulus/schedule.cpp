// Seeded jump schedule; the draw order is fixed (interval, then x, then y) so a seed always
// gives the same schedule whatever the session length.
#include "stimulus/schedule.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "fitting/core/random.hpp"

namespace chaserig::stimulus {

std::vector<ScheduledTarget> generate_schedule(const ScheduleOptions& o,
                                               const calibration::DisplayGeometry& display,
                                               std::optional<int> jumps,
                                               std::optional<double> duration_s) {
  if (jumps.has_value() == duration_s.has_value()) {
    throw std::invalid_argument("schedule: give either a number of jumps or a duration");
  }
  if (!(o.min_interval_s > 0.0) || !(o.max_interval_s >= o.min_interval_s)) {
    throw std::invalid_argument("schedule: intervals must satisfy 0 < min <= max, got [" +
                                std::to_string(o.min_interval_s) + ", " +
                                std::to_string(o.max_interval_s) + "]");
  }
  if (!(o.margin_m >= 0.0) || 2 * o.margin_m >= display.width_m ||
      2 * o.margin_m >= display.height_m) {
    throw std::invalid_argument("schedule: margin " + std::to_string(o.margin_m) +
                                " m leaves no room on the display");
  }
  if (jumps && (*jumps < 1 || *jumps > 10'000'000)) {
    throw std::invalid_argument("schedule: jumps must be in [1, 10000000]");
  }
  if (duration_s && !(*duration_s > 0.0 && *duration_s <= 7 * 24 * 3600.0)) {
    throw std::invalid_argument("schedule: duration must be positive and at most a week");
  }
  Rng rng(o.seed);

  std::vector<ScheduledTarget> out;
  double t = 0.0;
  for (int i = 0;; ++i) {
    if (jumps && i >= *jumps) break;
    if (duration_s && t >= *duration_s) break;
    ScheduledTarget s;
    s.index = i;
    s.onset_s = t;
    // Whole microseconds and micrometres: exactly what the events file records, so a replayed
    // schedule is the same schedule.
    s.duration_s = std::round(rng.uniform(o.min_interval_s, o.max_interval_s) * 1e6) / 1e6;
    s.x_m = std::round(rng.uniform(o.margin_m, display.width_m - o.margin_m) * 1e6) / 1e6;
    s.y_m = std::round(rng.uniform(o.margin_m, display.height_m - o.margin_m) * 1e6) / 1e6;
    if (duration_s && t + s.duration_s > *duration_s) s.duration_s = *duration_s - t;
    t += s.duration_s;
    out.push_back(s);
  }
  out.shrink_to_fit();  // held for the whole session: up to half of it would be growth slack
  return out;
}

double schedule_end_s(const std::vector<ScheduledTarget>& schedule) {
  return schedule.empty() ? 0.0 : schedule.back().onset_s + schedule.back().duration_s;
}

}  // namespace chaserig::stimulus
