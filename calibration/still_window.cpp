// Trailing-window stillness test and average.
#include "calibration/still_window.hpp"

#include <algorithm>
#include <cmath>

namespace chaserig::calibration {

std::optional<StillPoint> still_average(std::span<const TimedPoint> samples,
                                        const StillWindowOptions& options) {
  if (samples.empty()) return std::nullopt;
  const int64_t window_ns = static_cast<int64_t>(std::llround(options.window_s * 1e9));
  const int64_t end_ns = samples.back().time_ns;
  if (end_ns - samples.front().time_ns < window_ns) return std::nullopt;
  size_t first = samples.size() - 1;
  while (first > 0 && end_ns - samples[first - 1].time_ns <= window_ns) --first;
  const auto window = samples.subspan(first);
  if (static_cast<int>(window.size()) < options.min_samples) return std::nullopt;

  Vec3 sum{0, 0, 0};
  for (const auto& s : window) {
    for (double c : s.position_m) {
      if (!std::isfinite(c)) return std::nullopt;
    }
    sum = sum + s.position_m;
  }
  StillPoint out;
  out.samples = static_cast<int>(window.size());
  out.mean_m = (1.0 / static_cast<double>(window.size())) * sum;
  for (const auto& s : window) {
    out.spread_mm = std::max(out.spread_mm, 1e3 * norm(s.position_m - out.mean_m));
  }
  if (out.spread_mm > options.max_spread_mm) return std::nullopt;
  return out;
}

}  // namespace chaserig::calibration
