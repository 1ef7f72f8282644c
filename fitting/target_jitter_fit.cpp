// Piecewise endpoint-jitter fit: a robust pass (median scales, bounded penalties) to find gross
// outliers (decomposition and matching errors), then moment estimates on the rest, d by likelihood.
#include "fitting/target_jitter_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fitting/core/statistics.hpp"

namespace chaserig::fitting {
namespace {

constexpr double kMaxH = 10.0;
constexpr double kMaxC_m = 1.0;
constexpr double kMinVariance_m2 = 1e-12;  // (1 um)^2: keeps the log-likelihood finite

struct Reach {
  double l;
  Vec3 e;
};

class Fitter {
 public:
  Fitter(std::vector<Reach> reaches, const TargetJitterOptions& o)
      : r_(std::move(reaches)), o_(o), noise2_(o.endpoint_noise_m * o.endpoint_noise_m) {
    std::sort(r_.begin(), r_.end(), [](const Reach& a, const Reach& b) { return a.l < b.l; });
  }

  // robust: scales from median |e| (a uniform's median |e| is half its half-width) and a bounded
  // penalty per error, so gross outliers from decomposition errors cannot move d, h or c; used
  // to find the outliers before the moment fit.
  TargetJitterFit fit(bool robust) const {
    const int n = static_cast<int>(r_.size());
    TargetJitterFit best = constant();
    if (n < 2 * o_.min_per_side) return best;
    // Left side sizes from min_per_side to n - min_per_side, at most max_candidates of them.
    const int first = o_.min_per_side, last = n - o_.min_per_side;
    const int span = last - first;
    // The robust pass only has to find the outliers: a coarser search over d serves.
    const int candidates = robust ? std::min(o_.max_candidates, 100) : o_.max_candidates;
    const int count = std::max(1, std::min(candidates, span + 1));
    double best_nll = INFINITY;  // the constant fit is kept only if no split point exists
    int previous = -1;
    for (int i = 0; i < count; ++i) {
      const int left =
          count == 1
              ? first
              : first + static_cast<int>(std::lround(static_cast<double>(span) * i / (count - 1)));
      if (left == previous || r_[left - 1].l == r_[left].l) continue;
      previous = left;
      const double h = std::min(kMaxH, robust ? 2.0 * median_abs(0, left, true)
                                              : std::sqrt(3.0 * mean_excess(0, left, true)));
      const double c = std::min(kMaxC_m, robust ? 2.0 * median_abs(left, n, false)
                                                : std::sqrt(3.0 * mean_excess(left, n, false)));
      const double nll = neg_log_likelihood(left, h, c, robust);
      if (nll < best_nll) {
        best_nll = nll;
        best.h = h;
        best.c_m = c;
        best.d_m = 0.5 * (r_[left - 1].l + r_[left].l);
        best.piecewise = true;
      }
    }
    return best;
  }

  // No split: c over every reach, d at the nearest one and h = c / d, continuous there.
  TargetJitterFit constant() const {
    TargetJitterFit fit;
    fit.n_used = static_cast<int>(r_.size());
    fit.c_m = std::min(kMaxC_m, std::sqrt(3.0 * mean_excess(0, fit.n_used, false)));
    fit.d_m = r_.front().l;
    fit.h = std::min(kMaxH, fit.c_m / fit.d_m);
    return fit;
  }

  // Reaches whose worst axis error is within the outlier bound of `fit`.
  std::vector<Reach> inliers(const TargetJitterFit& fit) const {
    std::vector<Reach> kept;
    for (const Reach& x : r_) {
      const double eps = x.l <= fit.d_m ? fit.h * x.l : fit.c_m;
      const double bound = o_.outlier_factor * eps + 3.0 * o_.endpoint_noise_m;
      bool ok = true;
      for (int k = 0; k < o_.error_axes; ++k) ok = ok && std::abs(x.e[k]) <= bound;
      if (ok) kept.push_back(x);
    }
    return kept;
  }

 private:
  // Mean over reaches [from, to) and axes of e^2 - noise^2, divided by l^2 when `scaled`.
  double mean_excess(int from, int to, bool scaled) const {
    double sum = 0.0;
    for (int i = from; i < to; ++i) {
      const double w = scaled ? 1.0 / (r_[i].l * r_[i].l) : 1.0;
      for (int k = 0; k < o_.error_axes; ++k) sum += (r_[i].e[k] * r_[i].e[k] - noise2_) * w;
    }
    return std::max(0.0, sum / ((to - from) * o_.error_axes));
  }

  // Median over reaches [from, to) and axes of |e|, divided by l when `scaled`.
  double median_abs(int from, int to, bool scaled) const {
    std::vector<double> x;
    x.reserve(static_cast<std::size_t>((to - from) * o_.error_axes));
    for (int i = from; i < to; ++i) {
      for (int k = 0; k < o_.error_axes; ++k) {
        x.push_back(std::abs(r_[i].e[k]) / (scaled ? r_[i].l : 1.0));
      }
    }
    return median(std::move(x));
  }

  // Gaussian, with each error's penalty capped at 3 sigma when `bounded`.
  double neg_log_likelihood(int left, double h, double c, bool bounded) const {
    double nll = 0.0;
    for (int i = 0; i < static_cast<int>(r_.size()); ++i) {
      const double eps = i < left ? h * r_[i].l : c;
      const double v = std::max(kMinVariance_m2, eps * eps / 3.0 + noise2_);
      for (int k = 0; k < o_.error_axes; ++k) {
        const double z2 = r_[i].e[k] * r_[i].e[k] / v;
        nll += std::log(v) + (bounded ? std::min(z2, 9.0) : z2);
      }
    }
    return nll;
  }

  std::vector<Reach> r_;
  const TargetJitterOptions& o_;
  double noise2_;
};

}  // namespace

TargetJitterFit fit_target_jitter(const std::vector<EndpointSample>& samples,
                                  const TargetJitterOptions& options) {
  if (options.error_axes < 1 || options.error_axes > 3 || options.min_per_side < 1 ||
      options.max_candidates < 1) {
    throw std::invalid_argument("fit_target_jitter: bad options");
  }
  std::vector<Reach> usable;
  for (const auto& s : samples) {
    if (s.distance_m >= options.min_distance_m) usable.push_back({s.distance_m, s.error_m});
  }
  if (usable.empty()) {
    throw std::runtime_error("model fit: no reach of at least " +
                             std::to_string(options.min_distance_m) +
                             " m to fit eps_target from endpoint errors");
  }
  const Fitter all(usable, options);
  const TargetJitterFit rough = all.fit(true);
  std::vector<Reach> kept = all.inliers(rough);
  if (kept.empty()) return rough;
  TargetJitterFit fit = Fitter(std::move(kept), options).fit(false);
  fit.n_outliers = static_cast<int>(usable.size()) - fit.n_used;
  return fit;
}

}  // namespace chaserig::fitting
