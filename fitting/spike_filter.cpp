// The spike filter: a Hampel filter per run between gaps, with the trend taken out at a run's
// ends (Theil-Sen) so that a hand moving fast when a recording starts or a gap cuts it is kept.
#include "fitting/spike_filter.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "fitting/core/statistics.hpp"

namespace chaserig::fitting {
namespace {

// The median over pairs of samples[lo, lo + count) of their slope along axis k.
double median_slope(const std::vector<TimedPosition>& samples, std::size_t lo, std::size_t count,
                    int k) {
  std::vector<double> slopes;
  for (std::size_t a = lo; a < lo + count; ++a) {
    for (std::size_t b = a + 1; b < lo + count; ++b) {
      const double dt = samples[b].t_s - samples[a].t_s;
      if (dt > 0.0) slopes.push_back((samples[b].p[k] - samples[a].p[k]) / dt);
    }
  }
  return slopes.empty() ? 0.0 : median(std::move(slopes));
}

// Marks the samples of one run (no gap over max_gap_s inside) farther than spike_m from the
// per-axis median of the 7 around them (a Hampel filter with a fixed threshold).
void mark_spikes(const std::vector<TimedPosition>& samples, std::size_t first, std::size_t n,
                 double spike_m, std::vector<bool>& spike) {
  constexpr std::size_t kHalf = 3;
  if (n < 2 * kHalf + 1) return;
  std::array<double, 2 * kHalf + 1> w{};
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = first + r;
    const std::size_t lo = first + std::min(r >= kHalf ? r - kHalf : 0, n - w.size());
    // The median lies between the window's extremes, so a sample near all of them is no spike;
    // only the rest (a hand moving fast, a spike) need the medians.
    Vec3 far{};
    for (int k = 0; k < 3; ++k) {
      double least = samples[lo].p[k], most = least;
      for (std::size_t j = 1; j < w.size(); ++j) {
        least = std::min(least, samples[lo + j].p[k]);
        most = std::max(most, samples[lo + j].p[k]);
      }
      far[k] = std::max(samples[i].p[k] - least, most - samples[i].p[k]);
    }
    if (norm(far) <= spike_m) continue;
    // Inside a run the window is centred and the median of a hand moving steadily is the sample
    // itself; at a run's first and last samples it is not, and a hand moving fast there (a
    // recording started or a gap cut mid-reach) would read as a spike: there the window's trend
    // is taken out first, by the median of its pairwise slopes (Theil-Sen, robust to the spike).
    const bool centred = r >= kHalf && r + kHalf < n;
    Vec3 dev{};
    for (int k = 0; k < 3; ++k) {
      const double slope = centred ? 0.0 : median_slope(samples, lo, w.size(), k);
      for (std::size_t j = 0; j < w.size(); ++j) {
        w[j] = samples[lo + j].p[k] - slope * (samples[lo + j].t_s - samples[i].t_s);
      }
      std::nth_element(w.begin(), w.begin() + kHalf, w.end());
      dev[k] = samples[i].p[k] - w[kHalf];
    }
    spike[i] = norm(dev) > spike_m;
  }
}

}  // namespace

std::size_t drop_spikes(std::vector<TimedPosition>& samples, double spike_m, double max_gap_s) {
  const std::size_t n = samples.size();
  if (spike_m <= 0.0) return 0;
  std::vector<bool> spike(n, false);
  for (std::size_t first = 0; first < n;) {
    std::size_t end = first + 1;
    while (end < n && samples[end].t_s - samples[end - 1].t_s <= max_gap_s) ++end;
    mark_spikes(samples, first, end - first, spike_m, spike);
    first = end;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!spike[i]) samples[kept++] = samples[i];
  }
  samples.resize(kept);
  return n - kept;
}

}  // namespace chaserig::fitting
