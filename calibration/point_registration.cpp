// RANSAC over point triples picks the consensus, Umeyama refits on it until the inlier set settles.
#include "calibration/point_registration.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "calibration/calibration_file.hpp"
#include "fitting/core/random.hpp"

namespace chaserig::calibration {

namespace {

// Points spread along less than this (metres, second principal axis) count as collinear.
constexpr double kMinSpreadM = 1e-3;

Eigen::Matrix3Xd column_points(const std::vector<PointPair>& pairs, bool capture,
                               const std::vector<size_t>& which) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(which.size()));
  for (size_t j = 0; j < which.size(); ++j) {
    const auto& p = capture ? pairs[which[j]].capture_m : pairs[which[j]].screen_m;
    m.col(static_cast<Eigen::Index>(j)) << p[0], p[1], p[2];
  }
  return m;
}

// Second singular value of the centred points: 0 for collinear ones, metres otherwise.
double lateral_spread_m(const Eigen::Matrix3Xd& points) {
  const Eigen::Matrix3Xd centred = points.colwise() - points.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  return svd.singularValues()(1) / std::sqrt(static_cast<double>(points.cols()));
}

Eigen::Matrix4d fit(const std::vector<PointPair>& pairs, const std::vector<size_t>& which,
                    bool with_scale) {
  return Eigen::umeyama(column_points(pairs, true, which), column_points(pairs, false, which),
                        with_scale);
}

std::vector<double> residuals_mm(const std::vector<PointPair>& pairs, const Eigen::Matrix4d& T) {
  std::vector<double> out;
  for (const auto& pair : pairs)
    out.push_back(1e3 * norm(apply(T, pair.capture_m) - pair.screen_m));
  return out;
}

std::vector<size_t> inliers_of(const std::vector<double>& residuals, double inlier_mm) {
  std::vector<size_t> out;
  for (size_t i = 0; i < residuals.size(); ++i) {
    if (residuals[i] <= inlier_mm) out.push_back(i);
  }
  return out;
}

// The triples RANSAC tries: all of them when few, else `count` random ones (fixed seed).
std::vector<std::array<size_t, 3>> triples(size_t n, int count, unsigned seed) {
  std::vector<std::array<size_t, 3>> out;
  const double all =
      static_cast<double>(n) * static_cast<double>(n - 1) * static_cast<double>(n - 2) / 6.0;
  if (all <= count) {
    for (size_t a = 0; a < n; ++a)
      for (size_t b = a + 1; b < n; ++b)
        for (size_t c = b + 1; c < n; ++c) out.push_back({a, b, c});
    return out;
  }
  Rng rng(seed);
  const auto pick = [&] {
    return static_cast<size_t>(rng.uniform_int(0, static_cast<std::int64_t>(n) - 1));
  };
  while (out.size() < static_cast<size_t>(count)) {
    const size_t a = pick(), b = pick(), c = pick();
    if (a != b && b != c && a != c) out.push_back({a, b, c});
  }
  return out;
}

}  // namespace

Eigen::Matrix4d umeyama(const std::vector<PointPair>& pairs, bool with_scale) {
  std::vector<size_t> all(pairs.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  return fit(pairs, all, with_scale);
}

Registration register_points(const std::vector<PointPair>& pairs,
                             const RegistrationOptions& options) {
  if (pairs.size() < 3) {
    throw std::invalid_argument("point registration needs at least 3 point pairs, got " +
                                std::to_string(pairs.size()));
  }
  std::vector<size_t> all(pairs.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  for (bool capture : {true, false}) {
    if (lateral_spread_m(column_points(pairs, capture, all)) < kMinSpreadM) {
      throw std::invalid_argument(
          std::string("point registration: the ") + (capture ? "capture" : "screen") +
          " points are collinear (or coincide); spread them over the screen");
    }
  }

  // Consensus: the triple whose fit agrees with the most pairs (ties: the smaller residual sum).
  std::vector<size_t> best = all;
  if (pairs.size() > 3) {
    size_t best_count = 0;
    double best_sum = 0.0;
    for (const auto& t : triples(pairs.size(), options.ransac_iterations, options.seed)) {
      const std::vector<size_t> sample(t.begin(), t.end());
      if (lateral_spread_m(column_points(pairs, true, sample)) < kMinSpreadM) continue;
      const auto res = residuals_mm(pairs, fit(pairs, sample, options.with_scale));
      const auto in = inliers_of(res, options.inlier_mm);
      double sum = 0.0;
      for (size_t i : in) sum += res[i];
      if (in.size() > best_count || (in.size() == best_count && sum < best_sum)) {
        best_count = in.size();
        best_sum = sum;
        best = in;
      }
    }
  }

  Registration out;
  std::vector<size_t> inliers = best;
  for (int round = 0; round < 20; ++round) {
    if (inliers.size() < 3 || lateral_spread_m(column_points(pairs, true, inliers)) < kMinSpreadM) {
      break;
    }
    out.T_screen_from_capture = fit(pairs, inliers, options.with_scale);
    out.residuals_mm = residuals_mm(pairs, out.T_screen_from_capture);
    const auto next = inliers_of(out.residuals_mm, options.inlier_mm);
    if (next == inliers) break;
    inliers = next;
  }
  if (out.residuals_mm.empty()) {
    out.T_screen_from_capture = fit(pairs, all, options.with_scale);
    out.residuals_mm = residuals_mm(pairs, out.T_screen_from_capture);
    inliers = inliers_of(out.residuals_mm, options.inlier_mm);
  }
  out.scale = transform_scale(out.T_screen_from_capture);
  out.inlier.assign(pairs.size(), false);
  double sum_sq = 0.0;
  for (size_t i : inliers) {
    out.inlier[i] = true;
    sum_sq += out.residuals_mm[i] * out.residuals_mm[i];
  }
  out.inlier_count = static_cast<int>(inliers.size());
  out.rms_mm = inliers.empty() ? INFINITY : std::sqrt(sum_sq / static_cast<double>(inliers.size()));

  std::ostringstream why;
  if (out.inlier_count < 3 || 2 * out.inlier_count <= static_cast<int>(pairs.size())) {
    why << "only " << out.inlier_count << " of " << pairs.size() << " pairs agree within "
        << options.inlier_mm << " mm";
  } else if (out.rms_mm > options.max_rms_mm) {
    why << "RMS residual " << out.rms_mm << " mm is over the " << options.max_rms_mm << " mm limit";
  }
  out.refusal = why.str();
  out.accepted = out.refusal.empty();
  return out;
}

}  // namespace chaserig::calibration
