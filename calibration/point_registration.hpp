// Capture-to-screen point registration: Umeyama's least-squares similarity (rigid, or with scale)
// inside RANSAC and iterative re-fitting, per-point residuals, refusal of a poor fit.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::calibration {

struct PointPair {
  Vec3 capture_m;  // in the capture (tracker) frame
  Vec3 screen_m;   // the same physical point in the screen frame
};

struct RegistrationOptions {
  bool with_scale = false;
  double inlier_mm = 10.0;      // a pair further than this from the fit is an outlier
  double max_rms_mm = 5.0;      // refuse the calibration when the inliers' RMS is over this
  int ransac_iterations = 500;  // random 3-point samples; all triples when there are fewer
  unsigned seed = 1;
};

struct Registration {
  Eigen::Matrix4d T_screen_from_capture = Eigen::Matrix4d::Identity();
  double scale = 1.0;
  std::vector<double> residuals_mm;  // every pair, outliers included, in input order
  std::vector<bool> inlier;
  double rms_mm = 0.0;  // over inliers
  int inlier_count = 0;
  bool accepted = false;
  std::string refusal;  // why not accepted, empty when accepted
};

// The least-squares similarity (Umeyama 1991) mapping capture to screen over all pairs given.
Eigen::Matrix4d umeyama(const std::vector<PointPair>& pairs, bool with_scale);

// Throws std::invalid_argument for fewer than 3 pairs or (near-)collinear points; a fit that is
// possible but poor comes back with accepted = false and the reason.
Registration register_points(const std::vector<PointPair>& pairs,
                             const RegistrationOptions& options = {});

}  // namespace chaserig::calibration
