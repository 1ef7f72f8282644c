// The one median and percentile of the project (and the MAD-based robust standard deviation), so
// every folder agrees on even counts. Each takes its sample by value because it reorders it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace chaserig {

// The p-th percentile (p in [0, 100]) of a non-empty sample, by linear interpolation between the
// closest ranks: with the values sorted as x[0] <= ... <= x[n-1], h = (n - 1) * p / 100 and
// the result x[floor(h)] + (h - floor(h)) * (x[floor(h) + 1] - x[floor(h)]). This is numpy's
// default (Hyndman and Fan's type 7): percentile 0 is the minimum, 100 the maximum, and 50 the
// median below. Throws std::invalid_argument for an empty sample or p outside [0, 100].
inline double percentile(std::vector<double> x, double p) {
  if (x.empty()) throw std::invalid_argument("percentile of an empty sample");
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("percentile outside [0, 100]");
  const double h = static_cast<double>(x.size() - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const auto at_lo = x.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(x.begin(), at_lo, x.end());
  const double low = *at_lo;
  if (lo + 1 >= x.size()) return low;
  // After nth_element everything past lo is >= x[lo]; the next rank is the smallest of them.
  const double high = *std::min_element(at_lo + 1, x.end());
  return low + (h - static_cast<double>(lo)) * (high - low);
}

// Median of a non-empty sample: the middle value for an odd count, the mean of the two middle
// values for an even count (percentile 50 above). Throws std::invalid_argument when empty.
inline double median(std::vector<double> x) { return percentile(std::move(x), 50.0); }

// 1.4826 * median |x - median|: the standard deviation of a normal sample, unmoved by outliers.
inline double mad_sigma(std::vector<double> x) {
  const double m = median(x);
  for (double& v : x) v = std::abs(v - m);
  return 1.4826 * median(std::move(x));
}

}  // namespace chaserig
