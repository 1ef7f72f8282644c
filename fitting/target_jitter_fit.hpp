// eps_target(l) = h l for l <= d, c for l > d, fitted to per-axis endpoint errors against reach
// distance, for the model's goal = target + eps_target(l) U(-1, 1) on each axis.
#pragma once

#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

struct EndpointSample {
  double distance_m = 0.0;
  Vec3 error_m{};
};

struct TargetJitterOptions {
  int error_axes = 3;             // axes of error_m that carry data (2: x, y only)
  double endpoint_noise_m = 0.0;  // per-axis standard deviation of the decomposition's end points
  double min_distance_m = 0.005;  // nearer reaches say more about the noise than about h
  int min_per_side = 10;          // reaches needed on each side of d to place it
  int max_candidates = 400;       // values of d tried (spread evenly over the sorted distances)
  // Reaches with an axis error beyond this multiple of eps_target(l) of a robust first fit (median
  // scales, bounded penalties), plus three noise sigmas, are dropped; the model never exceeds 1.
  double outlier_factor = 2.0;
};

struct TargetJitterFit {
  double h = 0.0;
  double c_m = 0.0;
  double d_m = 0.0;
  bool piecewise = false;  // false: too few near reaches to place d; c fitted alone, h = c / d
  int n_used = 0;          // reaches
  int n_outliers = 0;
};

// Per axis the model's error is uniform with variance eps_target(l)^2 / 3, plus the measurement
// variance endpoint_noise^2. For each candidate d (between two observed distances):
//     h^2 = 3 mean over l <= d of (e^2 - noise^2) / l^2,   c^2 = 3 mean over l > d of (e^2 -
//     noise^2)
// (the moment estimates, exact maximisers below without noise), and d is the candidate whose
// Gaussian likelihood of the errors under those variances is largest, fitted to the reaches left
// after the robust pass has dropped the outliers. Bounded to h <= 10,
// c <= 1 m. With fewer than 2 min_per_side usable reaches, the constant fit is returned.
// Throws std::runtime_error when no reach is usable.
TargetJitterFit fit_target_jitter(const std::vector<EndpointSample>& samples,
                                  const TargetJitterOptions& options = {});

}  // namespace chaserig::fitting
