// The two-sample KS test: the statistic on hand-worked samples (ties included), the Kolmogorov
// survival function against its tabulated values, and p-values uniform under the null.
#include "fitting/core/ks_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fitting/core/random.hpp"

namespace chaserig {
namespace {

TEST(KsTest, StatisticOfDisjointSamplesIsOne) {
  const auto r = ks_two_sample({1, 2, 3, 4}, {5, 6, 7, 8, 9});
  EXPECT_DOUBLE_EQ(r.statistic, 1.0);
  EXPECT_EQ(r.n_a, 4);
  EXPECT_EQ(r.n_b, 5);
  EXPECT_LT(r.p_value, 0.02);
}

TEST(KsTest, StatisticOfEqualSamplesIsZeroWithPValueOne) {
  const auto r = ks_two_sample({3, 1, 2}, {1, 2, 3});
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_EQ(r.p_value, 1.0);
}

TEST(KsTest, TiedValuesStepBothDistributionsBeforeComparing) {
  // F_a(1) = 2/3, F_b(1) = 1/3; at 2 both reach 1. Stepping one copy at a time would give 2/3.
  EXPECT_DOUBLE_EQ(ks_two_sample({1, 1, 2}, {1, 2, 2}).statistic, 1.0 / 3.0);
  // Integer counts (corrections per target): F_a(0) = 0.75, F_b(0) = 0.25.
  EXPECT_DOUBLE_EQ(ks_two_sample({0, 0, 0, 1}, {0, 1, 1, 2}).statistic, 0.5);
}

TEST(KsTest, KolmogorovSurvivalMatchesItsTable) {
  // P(K > lambda): 1 - 0.730000 at 1, the familiar 5% and 1% points 1.3581 and 1.6276.
  EXPECT_NEAR(kolmogorov_survival(1.0), 0.2700, 1e-4);
  EXPECT_NEAR(kolmogorov_survival(1.3581), 0.0500, 1e-4);
  EXPECT_NEAR(kolmogorov_survival(1.6276), 0.0100, 1e-4);
  EXPECT_NEAR(kolmogorov_survival(0.5), 0.9639, 1e-4);
  EXPECT_EQ(kolmogorov_survival(0.0), 1.0);
  // The two series agree where the implementation switches between them.
  EXPECT_NEAR(kolmogorov_survival(1.18 - 1e-9), kolmogorov_survival(1.18), 1e-9);
}

TEST(KsTest, CriticalValueIsTheAsymptoticFormula) {
  // c(0.05) = 1.3581, c(0.001) = 1.9495.
  EXPECT_NEAR(ks_critical_value(0.05, 100, 100), 1.3581 * std::sqrt(0.02), 1e-4);
  EXPECT_NEAR(ks_critical_value(0.001, 50, 200), 1.9495 * std::sqrt(250.0 / 10000.0), 1e-4);
}

TEST(KsTest, PValuesAreUniformUnderTheNull) {
  Rng rng(11);
  int below_5 = 0, below_20 = 0;
  constexpr int kTrials = 2000;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<double> a(60), b(80);
    for (double& x : a) x = rng.normal(0.0, 1.0);
    for (double& x : b) x = rng.normal(0.0, 1.0);
    const double p = ks_two_sample(a, b).p_value;
    below_5 += p < 0.05;
    below_20 += p < 0.20;
  }
  // Binomial sd at 2000 trials: 0.5% and 0.9%; the bounds are about 4 sd.
  EXPECT_NEAR(below_5 / double(kTrials), 0.05, 0.02);
  EXPECT_NEAR(below_20 / double(kTrials), 0.20, 0.036);
}

TEST(KsTest, ShiftedSamplesAreRejected) {
  Rng rng(12);
  std::vector<double> a(80), b(80);
  for (double& x : a) x = rng.normal(0.0, 1.0);
  for (double& x : b) x = rng.normal(1.0, 1.0);
  const auto r = ks_two_sample(a, b);
  EXPECT_GT(r.statistic, ks_critical_value(0.001, 80, 80));
  EXPECT_LT(r.p_value, 0.001);
}

TEST(KsTest, EmptyOrNonFiniteSamplesAreRefused) {
  EXPECT_THROW(ks_two_sample({}, {1.0}), std::invalid_argument);
  EXPECT_THROW(ks_two_sample({1.0, NAN}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig
