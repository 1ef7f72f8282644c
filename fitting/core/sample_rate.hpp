// The sampling rate of a time column, as the import and the decomposition's uniform grid take
// it: the mean of its regular steps, robust to rounded times, dropped samples and gaps.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "fitting/core/statistics.hpp"

namespace chaserig {

// The mean rate of the steps within half a step of the median one (0 when the median step is
// not positive). Not the median itself: times written to the microsecond make every step off by
// up to the rounding (1/240 s reads as 4.167 or 4.166 ms, and 1 / 4.167 ms is 239.98 Hz), and
// a clock of milliseconds gives steps of 4 and 5 ms at 240 Hz, whose median is 250 Hz. Half a
// step either way keeps both and leaves out dropped samples and gaps.
inline double mean_step_rate_hz(std::span<const double> times_s) {
  if (times_s.size() < 2) return 0.0;
  std::vector<double> steps(times_s.size() - 1);
  for (std::size_t i = 1; i < times_s.size(); ++i) steps[i - 1] = times_s[i] - times_s[i - 1];
  const double typical = median(steps);
  if (!(typical > 0.0)) return 0.0;
  double sum = 0.0;
  std::size_t regular = 0;
  for (const double d : steps) {
    if (std::abs(d - typical) > 0.5 * typical) continue;
    sum += d;
    ++regular;
  }
  return static_cast<double>(regular) / sum;
}

}  // namespace chaserig
