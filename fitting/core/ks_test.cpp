// The two-sample Kolmogorov-Smirnov statistic and its asymptotic p-value, written from the
// definitions (Kolmogorov 1933, Smirnov 1948) and Stephens' (1970) finite-sample correction.
#include "fitting/core/ks_test.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace chaserig {

KsResult ks_two_sample(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("KS test of an empty sample");
  for (const auto* s : {&a, &b}) {
    for (double x : *s) {
      if (!std::isfinite(x)) throw std::invalid_argument("KS test of a non-finite value");
    }
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  // Once one sample is used up its F is 1 and the other's only rises toward 1: D is already found.
  KsResult r;
  r.statistic = d;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  r.p_value = ks_p_value(d, r.n_a, r.n_b);
  return r;
}

double kolmogorov_survival(double lambda) {
  if (lambda <= 0.0) return 1.0;
  constexpr double pi = std::numbers::pi;
  if (lambda < 1.18) {
    const double y = -pi * pi / (8.0 * lambda * lambda);
    double cdf = 0.0;
    for (int k = 1; k <= 7; ++k) {
      const double m = 2.0 * k - 1.0;
      cdf += std::exp(m * m * y);
    }
    return std::clamp(1.0 - std::sqrt(2.0 * pi) / lambda * cdf, 0.0, 1.0);
  }
  double q = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    q += (k % 2 == 1 ? 2.0 : -2.0) * term;
    if (term < 1e-17) break;
  }
  return std::clamp(q, 0.0, 1.0);
}

double ks_p_value(double statistic, int n_a, int n_b) {
  if (n_a <= 0 || n_b <= 0) throw std::invalid_argument("KS p-value of an empty sample");
  const double n = static_cast<double>(n_a) * n_b / (static_cast<double>(n_a) + n_b);
  const double root = std::sqrt(n);
  return kolmogorov_survival((root + 0.12 + 0.11 / root) * statistic);
}

double ks_critical_value(double alpha, int n_a, int n_b) {
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("KS alpha outside (0, 1)");
  if (n_a <= 0 || n_b <= 0) throw std::invalid_argument("KS critical value of an empty sample");
  const double c = std::sqrt(-0.5 * std::log(alpha / 2.0));
  return c * std::sqrt((static_cast<double>(n_a) + n_b) / (static_cast<double>(n_a) * n_b));
}

}  // namespace chaserig
