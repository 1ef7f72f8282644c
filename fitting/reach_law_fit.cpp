// Reach-duration law: bounded two-parameter least squares, one robust trimming pass, and the
// uniform half-width from the residual variance (see the header for the definition).
#include "fitting/reach_law_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fitting/sample_statistics.hpp"

namespace chaserig::fitting {
namespace {

struct Line {
  double a, b;
};

Line least_squares(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<bool>& keep) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!keep[i]) continue;
    n += 1;
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double det = n * sxx - sx * sx;
  Line l{(n * sxy - sx * sy) / det, (sxx * sy - sx * sxy) / det};
  if (l.a < 0.0) l = {0.0, sy / n};
  if (l.b < 0.0) l = {sxy / sxx, 0.0};
  return l;
}

}  // namespace

ReachLawFit fit_reach_law(const std::vector<double>& distance_m,
                          const std::vector<double>& duration_s, const ReachLawOptions& options) {
  const std::size_t n = distance_m.size();
  if (duration_s.size() != n) throw std::invalid_argument("fit_reach_law: size mismatch");
  if (static_cast<int>(n) < options.min_reaches) {
    throw std::runtime_error("model fit: only " + std::to_string(n) +
                             " primary reaches were matched to stimuli; T_reach = a l + b needs at "
                             "least " +
                             std::to_string(options.min_reaches));
  }
  const auto [lo, hi] = std::minmax_element(distance_m.begin(), distance_m.end());
  if (*hi - *lo < 0.01) {
    throw std::runtime_error(
        "model fit: the primary reaches' distances span less than 1 cm; T_reach's slope is not "
        "identifiable");
  }
  std::vector<bool> keep(n, true);
  Line line = least_squares(distance_m, duration_s, keep);
  std::vector<double> residual(n);
  for (std::size_t i = 0; i < n; ++i)
    residual[i] = duration_s[i] - (line.a * distance_m[i] + line.b);
  const double centre = median(residual);
  const double sigma = mad_sigma(residual);
  int outliers = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(residual[i] - centre) > options.outlier_sigmas * sigma) {
      keep[i] = false;
      ++outliers;
    }
  }
  if (static_cast<int>(n) - outliers < options.min_reaches) {
    std::fill(keep.begin(), keep.end(), true);
    outliers = 0;
  }
  line = least_squares(distance_m, duration_s, keep);

  double mean_y = 0, used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) {
      mean_y += duration_s[i];
      used += 1;
    }
  }
  mean_y /= used;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const double r = duration_s[i] - (line.a * distance_m[i] + line.b);
    ss_res += r * r;
    ss_tot += (duration_s[i] - mean_y) * (duration_s[i] - mean_y);
  }
  ReachLawFit fit;
  fit.a_s_per_m = line.a;
  fit.b_s = line.b;
  fit.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
  const double variance = ss_res / std::max(1.0, used - 2.0);
  const double noise2 = options.duration_noise_s * options.duration_noise_s;
  fit.eps_reach_s = std::sqrt(3.0 * std::max(0.0, variance - noise2));
  fit.n_used = static_cast<int>(used);
  fit.n_outliers = outliers;
  return fit;
}

}  // namespace chaserig::fitting
