// Reach-duration law: bounded two-parameter least squares, one robust trimming pass, and the
// uniform half-width from the residual variance (see the header for the definition).
#include "fitting/reach_law_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fitting/core/statistics.hpp"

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

// Negative log-likelihood of the kept durations under the model's own error law: uniform of
// half-width e around the line, blurred by Gaussian noise of sd s, with a 1 % floor of outliers
// spread over 2 s so that one wrong match cannot dominate.
double uniform_nll(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<bool>& keep, double a, double b, double e, double s) {
  if (a < 0.0 || b < 0.0 || e <= 0.0) return INFINITY;
  constexpr double kOutlier = 0.01, kOutlierRange_s = 2.0;
  const double k = 1.0 / (s * std::sqrt(2.0));
  double nll = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!keep[i]) continue;
    const double r = y[i] - (a * x[i] + b);
    const double p = 0.5 * (std::erf((r + e) * k) - std::erf((r - e) * k)) / (2.0 * e);
    nll -= std::log((1.0 - kOutlier) * p + kOutlier / kOutlierRange_s);
  }
  return nll;
}

// Nelder-Mead over (a, b, e) from the least-squares start, restarted once; bounded iterations.
Line uniform_likelihood_line(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<bool>& keep, Line start, double e0, double s) {
  using P = std::array<double, 3>;
  auto f = [&](const P& p) { return uniform_nll(x, y, keep, p[0], p[1], p[2], s); };
  P best{start.a, start.b, e0};
  for (int restart = 0; restart < 2; ++restart) {
    std::array<P, 4> v{best, best, best, best};
    v[1][0] += std::max(0.02, 0.1 * best[0]);
    v[2][1] += 0.02;
    v[3][2] *= 1.1;
    std::array<double, 4> fv;
    for (int i = 0; i < 4; ++i) fv[i] = f(v[i]);
    for (int iter = 0; iter < 400; ++iter) {
      std::array<int, 4> order{0, 1, 2, 3};
      std::sort(order.begin(), order.end(), [&](int i, int j) { return fv[i] < fv[j]; });
      const int lo = order[0], hi = order[3], second = order[2];
      double size = 0.0;
      for (int k = 0; k < 3; ++k) size = std::max(size, std::abs(v[hi][k] - v[lo][k]));
      if (fv[hi] - fv[lo] < 1e-10 * std::abs(fv[lo]) + 1e-9 || size < 1e-8) break;
      P centroid{};
      for (int i : {order[0], order[1], order[2]}) {
        for (int k = 0; k < 3; ++k) centroid[k] += v[i][k] / 3.0;
      }
      auto along = [&](double t) {
        P p;
        for (int k = 0; k < 3; ++k) p[k] = centroid[k] + t * (v[hi][k] - centroid[k]);
        return p;
      };
      const P reflected = along(-1.0);
      const double fr = f(reflected);
      if (fr < fv[lo]) {
        const P expanded = along(-2.0);
        const double fe = f(expanded);
        v[hi] = fe < fr ? expanded : reflected;
        fv[hi] = std::min(fe, fr);
      } else if (fr < fv[second]) {
        v[hi] = reflected;
        fv[hi] = fr;
      } else {
        const P contracted = along(0.5);
        const double fc = f(contracted);
        if (fc < fv[hi]) {
          v[hi] = contracted;
          fv[hi] = fc;
        } else {
          for (int i = 0; i < 4; ++i) {
            if (i == lo) continue;
            for (int k = 0; k < 3; ++k) v[i][k] = v[lo][k] + 0.5 * (v[i][k] - v[lo][k]);
            fv[i] = f(v[i]);
          }
        }
      }
    }
    best = v[std::min_element(fv.begin(), fv.end()) - fv.begin()];
  }
  return {best[0], best[1]};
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
  if (options.method == ReachLawMethod::kUniformLikelihood) {
    double ss = 0.0, used = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      const double r = duration_s[i] - (line.a * distance_m[i] + line.b);
      ss += r * r;
      used += 1.0;
    }
    const double spread = std::sqrt(ss / used);
    // The blur is the decomposition's duration error, floored at 2 % of the spread (and 0.1 ms) so
    // the likelihood stays smooth for exact durations.
    const double blur = std::max({options.duration_noise_s, 0.02 * spread, 1e-4});
    line = uniform_likelihood_line(distance_m, duration_s, keep, line,
                                   std::max(1e-3, std::sqrt(3.0) * spread), blur);
  }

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
