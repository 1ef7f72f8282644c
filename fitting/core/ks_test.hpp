// The two-sample Kolmogorov-Smirnov test: the statistic, its p-value from the asymptotic
// Kolmogorov distribution with Stephens' small-sample correction, and the critical value.
#pragma once

#include <vector>

namespace chaserig {

struct KsResult {
  double statistic = 0.0;  // D = sup |F_a(x) - F_b(x)|, in [0, 1]
  double p_value = 1.0;    // of D or larger under "both samples come from one distribution"
  int n_a = 0;
  int n_b = 0;
};

// Ties (within or across samples) are handled exactly: both empirical distribution functions
// step past every copy of a value before they are compared. Throws std::invalid_argument for an
// empty sample or a non-finite value.
KsResult ks_two_sample(std::vector<double> a, std::vector<double> b);

// Q_KS(lambda) = 2 sum_{k>=1} (-1)^(k-1) exp(-2 k^2 lambda^2): the probability that the
// Kolmogorov distribution exceeds lambda. Below lambda = 1.18 the alternating series converges
// slowly, so there the complement is taken from the theta-function form
// sqrt(2 pi) / lambda sum_{k>=1} exp(-(2k-1)^2 pi^2 / (8 lambda^2)).
double kolmogorov_survival(double lambda);

// p-value of D for samples of n_a and n_b: Q_KS((sqrt(n) + 0.12 + 0.11 / sqrt(n)) D) with
// n = n_a n_b / (n_a + n_b) (Stephens 1970), accurate already for n of about 4 and more.
double ks_p_value(double statistic, int n_a, int n_b);

// The D above which the test rejects at level alpha (asymptotically):
// c(alpha) sqrt((n_a + n_b) / (n_a n_b)), c(alpha) = sqrt(-ln(alpha / 2) / 2).
double ks_critical_value(double alpha, int n_a, int n_b);

}  // namespace chaserig
