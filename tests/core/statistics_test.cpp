// The one median and percentile: odd and even counts, the type-7 interpolation (numpy's
// default; the expected values are numpy.percentile's), and the errors.
#include "fitting/core/statistics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace chaserig {
namespace {

TEST(Statistics, MedianOfAnOddCountIsTheMiddleValue) {
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median({2.0}), 2.0);
}

TEST(Statistics, MedianOfAnEvenCountIsTheMeanOfTheTwoMiddleValues) {
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({1.0, 2.0}), 1.5);
  EXPECT_EQ(median({7.0, 7.0, 1.0, 100.0}), 7.0);
  EXPECT_DOUBLE_EQ(median({0.010, 0.012, 0.011, 0.020}), 0.0115);
}

TEST(Statistics, PercentileInterpolatesBetweenTheClosestRanks) {
  const std::vector<double> x{10.0, 40.0, 20.0, 30.0};  // sorted: 10 20 30 40
  EXPECT_EQ(percentile(x, 0.0), 10.0);
  EXPECT_EQ(percentile(x, 100.0), 40.0);
  EXPECT_EQ(percentile(x, 50.0), 25.0);
  // numpy.percentile([10, 20, 30, 40], [25, 75, 90]) = [17.5, 32.5, 37.0]
  EXPECT_DOUBLE_EQ(percentile(x, 25.0), 17.5);
  EXPECT_DOUBLE_EQ(percentile(x, 75.0), 32.5);
  EXPECT_DOUBLE_EQ(percentile(x, 90.0), 37.0);
  // numpy.percentile([1, 2, 3, 4, 5], 95) = 4.8
  EXPECT_DOUBLE_EQ(percentile({5.0, 4.0, 3.0, 2.0, 1.0}, 95.0), 4.8);
  EXPECT_EQ(percentile({3.0}, 95.0), 3.0);
}

TEST(Statistics, PercentileAndMedianRejectWhatHasNoAnswer) {
  EXPECT_THROW(median({}), std::invalid_argument);
  EXPECT_THROW(percentile({}, 50.0), std::invalid_argument);
  EXPECT_THROW(percentile({1.0}, -1.0), std::invalid_argument);
  EXPECT_THROW(percentile({1.0}, 100.5), std::invalid_argument);
}

TEST(Statistics, MadSigmaIgnoresOutliers) {
  // median 3, |x - 3| = 2 1 0 1 97 -> median 1
  EXPECT_DOUBLE_EQ(mad_sigma({1.0, 2.0, 3.0, 4.0, 100.0}), 1.4826);
}

}  // namespace
}  // namespace chaserig
