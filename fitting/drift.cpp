// Slow drift removal: the drift's velocity per block, from how far the positions move while the
// hand is still, subtracted from a segment when it carries the positions drift_m or more.
#include "fitting/drift.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace chaserig::fitting {

double remove_drift(Segment& seg, const PreprocessOptions& options) {
  const std::size_t n = seg.size();
  if (options.drift_m <= 0.0 || n < 16) return 0.0;
  const double rate = 1.0 / seg.dt_s;
  const auto block = std::max<std::size_t>(
      16, static_cast<std::size_t>(std::lround(options.drift_window_s * rate)));
  const std::size_t blocks = std::max<std::size_t>(1, n / block);
  std::vector<Vec3> velocity(blocks, Vec3{});  // the drift's, per block (0 = none found)
  bool any = false;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t from = b * block, to = b + 1 == blocks ? n : from + block;
    // Runs of still samples: over each the positions should not move, so what they moved over
    // all of them, per second still, is the drift's velocity (the filtered positions' noise
    // enters twice per run, not once per sample as in a mean of velocities).
    std::vector<std::pair<Vec3, double>> runs;  // displacement, duration
    Vec3 moved{};
    double still_s = 0.0;
    for (std::size_t i = from; i < to;) {
      if (seg.speed_mps[i] >= options.drift_quiet_mps) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < to && seg.speed_mps[j + 1] < options.drift_quiet_mps) ++j;
      if (j > i) {
        const Vec3 dx = seg.filtered_position_m[j] - seg.filtered_position_m[i];
        const double length = static_cast<double>(j - i) * seg.dt_s;
        runs.push_back({dx, length});
        moved = moved + dx;
        still_s += length;
      }
      i = j + 1;
    }
    if (runs.size() < 4 || still_s < 0.5) continue;
    const Vec3 w = (1.0 / still_s) * moved;
    Vec3 spread{};  // the estimate's variance from the runs' scatter about it
    for (const auto& [dx, length] : runs) {
      for (int k = 0; k < 3; ++k) spread[k] += std::pow(dx[k] - w[k] * length, 2);
    }
    double chi2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double var = spread[k] / (still_s * still_s);
      chi2 += var > 0.0 ? w[k] * w[k] / var : 0.0;
    }
    // Within about 4.5 standard errors of no drift (chi-square of 3 axes below 20; the reaches'
    // tails make clean sessions' scatter a little wider than normal).
    if (chi2 < 20.0) continue;
    velocity[b] = w;
    any = true;
  }
  if (!any) return 0.0;
  // Piecewise-constant velocity, so the drift is piecewise linear and 0 at the segment's start.
  std::vector<Vec3> offset(n);
  Vec3 d{};
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    offset[i] = d;
    largest = std::max(largest, norm(d));
    d = d + seg.dt_s * velocity[std::min(blocks - 1, i / block)];
  }
  if (largest < options.drift_m) return 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& w = velocity[std::min(blocks - 1, i / block)];
    seg.position_m[i] = seg.position_m[i] - offset[i];
    seg.filtered_position_m[i] = seg.filtered_position_m[i] - offset[i];
    seg.velocity_mps[i] = seg.velocity_mps[i] - w;
    seg.speed_mps[i] = norm(seg.velocity_mps[i]);
  }
  return largest;
}

}  // namespace chaserig::fitting
