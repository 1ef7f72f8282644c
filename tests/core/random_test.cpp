// Rng against fixed expected values (the same under gcc and clang, libstdc++ and libc++: the
// whole point of owning the distributions), plus the moments of many draws.
#include "fitting/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace chaserig {
namespace {

// The expected values were printed with %.17g from one build and are hard-coded so that any
// other build (another compiler, standard library or optimisation) must reproduce them exactly.
TEST(Rng, EngineWordsAreTheStandardMt19937_64) {
  Rng r(42);
  EXPECT_EQ(r.next(), 13930160852258120406ULL);
  EXPECT_EQ(r.next(), 11788048577503494824ULL);
  EXPECT_EQ(r.next(), 13874630024467741450ULL);
}

TEST(Rng, UniformGivesFixedValuesForASeed) {
  Rng r(42);
  EXPECT_EQ(r.uniform(0.1, 1.6), 1.2327332994318085);
  EXPECT_EQ(r.uniform(0.1, 1.6), 1.0585470907820462);
  EXPECT_EQ(r.uniform(0.1, 1.6), 1.2282178011220399);
}

TEST(Rng, UniformIntGivesFixedValuesForASeed) {
  Rng r(42);
  const std::vector<std::int64_t> expected{-1, -3, 6, 6, 2};
  for (const auto e : expected) EXPECT_EQ(r.uniform_int(-3, 7), e);
}

TEST(Rng, NormalGivesFixedValuesForASeed) {
  Rng r(42);
  EXPECT_EQ(r.normal(1.0, 2.0), 3.5876408465458733);
  EXPECT_EQ(r.normal(1.0, 2.0), 2.4099765328417195);
  EXPECT_EQ(r.normal(1.0, 2.0), 1.7959547923675774);
  EXPECT_EQ(r.normal(1.0, 2.0), -0.14818961344052273);
}

TEST(Rng, ChanceGivesFixedValuesForASeed) {
  Rng r(42);
  const std::vector<bool> expected{false, false, false, true, false};
  for (const bool e : expected) EXPECT_EQ(r.chance(0.5), e);
}

TEST(Rng, UniformStaysInItsHalfOpenRangeWithTheRightMoments) {
  Rng r(7);
  constexpr int n = 200'000;
  double sum = 0.0, sum2 = 0.0, lo = 1e9, hi = -1e9;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Uniform on [-2, 3): mean 0.5, variance 25/12; 5 standard errors of the mean.
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(25.0 / 12.0 / n));
  EXPECT_NEAR(var, 25.0 / 12.0, 0.02);
  EXPECT_LT(lo, -1.999);
  EXPECT_GT(hi, 2.999);
}

TEST(Rng, UniformIntReachesEveryValueEquallyOften) {
  Rng r(11);
  constexpr int n = 120'000, k = 6;
  std::vector<int> count(k, 0);
  for (int i = 0; i < n; ++i) {
    const auto v = r.uniform_int(10, 10 + k - 1);
    ASSERT_GE(v, 10);
    ASSERT_LE(v, 10 + k - 1);
    ++count[static_cast<std::size_t>(v - 10)];
  }
  // Binomial(n, 1/6): sd ~ 129; 5 sd either side.
  for (const int c : count) EXPECT_NEAR(c, n / k, 650);
}

TEST(Rng, UniformIntHandlesDegenerateAndFullRanges) {
  Rng r(3);
  EXPECT_EQ(r.uniform_int(5, 5), 5);
  EXPECT_THROW(r.uniform_int(6, 5), std::invalid_argument);
  Rng a(3), b(3);
  EXPECT_EQ(a.uniform_int(INT64_MIN, INT64_MAX), static_cast<std::int64_t>(b.next()));
}

TEST(Rng, NormalHasTheRightMeanAndStandardDeviation) {
  Rng r(5);
  constexpr int n = 200'000;
  double sum = 0.0, sum2 = 0.0;
  int beyond_2sd = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal(-1.0, 0.5);
    sum += z;
    sum2 += z * z;
    if (std::abs(z + 1.0) > 1.0) ++beyond_2sd;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, -1.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.5, 0.005);
  // P(|z| > 2) = 4.55 % for a normal.
  EXPECT_NEAR(static_cast<double>(beyond_2sd) / n, 0.0455, 0.003);
}

TEST(Rng, ZeroSdGivesTheMean) {
  Rng r(1);
  EXPECT_EQ(r.normal(2.5, 0.0), 2.5);
  EXPECT_EQ(r.normal(2.5, 0.0), 2.5);
}

TEST(Rng, ChanceFollowsItsProbability) {
  Rng r(13);
  constexpr int n = 100'000;
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += r.chance(0.3) ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 5 * std::sqrt(0.3 * 0.7 / n));
  EXPECT_FALSE(r.chance(0.0));
  EXPECT_TRUE(r.chance(1.0));
}

}  // namespace
}  // namespace chaserig
