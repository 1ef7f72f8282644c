// Small robust statistics shared by the model fit: median and the MAD-based standard deviation.
// Both take their argument by value because they reorder it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace chaserig::fitting {

// Median of a non-empty sample (mean of the two middle values for an even count).
inline double median(std::vector<double> x) {
  const std::size_t n = x.size();
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(x.begin(), mid, x.end());
  if (n % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(x.begin(), mid));
}

// 1.4826 * median |x - median|: the standard deviation of a normal sample, unmoved by outliers.
inline double mad_sigma(std::vector<double> x) {
  const double m = median(x);
  for (double& v : x) v = std::abs(v - m);
  return 1.4826 * median(std::move(x));
}

}  // namespace chaserig::fitting
