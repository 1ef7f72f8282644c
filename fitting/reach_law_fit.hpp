// T_reach(l) = a l + b fitted to primary reaches (uniform likelihood or least squares), and
// eps_reach from the spread of the residuals, defined so that simulating with it reproduces it.
#pragma once

#include <vector>

namespace chaserig::fitting {

struct ReachLawFit {
  double a_s_per_m = 0.0;
  double b_s = 0.0;
  double r2 = 0.0;           // of the kept reaches
  double eps_reach_s = 0.0;  // half-width of the uniform duration jitter
  int n_used = 0;
  int n_outliers = 0;  // reaches dropped as outliers before the final fit
};

enum class ReachLawMethod {
  kLeastSquares,       // a, b by ordinary least squares (the paper)
  kUniformLikelihood,  // a, b by maximum likelihood under the model's own residual law
};

struct ReachLawOptions {
  // Least squares is optimal for normal residuals; the model's are uniform, for which the
  // likelihood (uniform of half-width e, blurred by duration_noise_s, with a 1 % outlier floor)
  // pins the line by the sharp edges of the residual band and halves the error of a and b or
  // better. Both give the same line for symmetric residuals on average.
  ReachLawMethod method = ReachLawMethod::kUniformLikelihood;
  // Standard deviation of the duration error of the decomposition; its variance is removed from
  // the residual variance before eps_reach is computed.
  double duration_noise_s = 0.0;
  // Residuals beyond this many robust standard deviations are dropped and the fit repeated. The
  // model's own residuals are uniform and never exceed 1.35 robust (MAD) standard deviations, so
  // only reaches the matching got wrong (a missed primary, a merged pair) fall here.
  double outlier_sigmas = 4.0;
  int min_reaches = 5;
};

// The model draws duration = a l + b + eps_reach U(-1, 1), whose residual variance is
// eps_reach^2 / 3; measured durations add the decomposition's error, so
//     eps_reach = sqrt(3 max(0, var(residual) - duration_noise_s^2)),
// with var taken over n - 2 degrees of freedom about the fitted line. The likelihood is
// minimised by Nelder-Mead from the least-squares line (bounded iterations). a and b are bounded to
// a >= 0, b >= 0 (a negative slope or intercept is refitted with it fixed at 0). Throws
// std::runtime_error when fewer than min_reaches are given or their distances span less than 1 cm.
ReachLawFit fit_reach_law(const std::vector<double>& distance_m,
                          const std::vector<double>& duration_s,
                          const ReachLawOptions& options = {});

}  // namespace chaserig::fitting
