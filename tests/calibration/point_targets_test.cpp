// The point-calibration target grid: the count asked for, inside the margin, spanning a plane,
// and a clear error when the margin leaves no room.
#include "calibration/point_targets.hpp"

#include <gtest/gtest.h>

#include <set>

namespace chaserig::calibration {
namespace {

TEST(PointTargets, NineOnThePapersPanelAreAThreeByThreeGridInsideTheMargin) {
  const DisplayGeometry d;
  const auto t = point_targets(d, 9, 0.05);
  ASSERT_EQ(t.size(), 9u);
  std::set<double> xs, ys;
  for (const auto& p : t) {
    EXPECT_GE(p[0], 0.05 - 1e-12);
    EXPECT_LE(p[0], d.width_m - 0.05 + 1e-12);
    EXPECT_GE(p[1], 0.05 - 1e-12);
    EXPECT_LE(p[1], d.height_m - 0.05 + 1e-12);
    xs.insert(p[0]);
    ys.insert(p[1]);
  }
  EXPECT_EQ(xs.size(), 3u);
  EXPECT_EQ(ys.size(), 3u);
  EXPECT_DOUBLE_EQ(t.front()[0], 0.05);  // top-left first
  EXPECT_DOUBLE_EQ(t.front()[1], d.height_m - 0.05);
}

TEST(PointTargets, AnyCountSpansTwoRowsAndCentresAShortLastRow) {
  const DisplayGeometry d;
  for (int n = 3; n <= 20; ++n) {
    const auto t = point_targets(d, n, 0.05);
    ASSERT_EQ(t.size(), static_cast<size_t>(n));
    std::set<double> ys;
    for (const auto& p : t) ys.insert(p[1]);
    EXPECT_GE(ys.size(), 2u) << n;
  }
  const auto five = point_targets(d, 5, 0.05);  // 3 + 2: the two sit between the three
  ASSERT_EQ(five.size(), 5u);
  EXPECT_GT(five[3][0], five[0][0]);
  EXPECT_LT(five[4][0], five[2][0]);
}

TEST(PointTargets, RefusesTooFewOrNoRoom) {
  EXPECT_THROW(point_targets(DisplayGeometry{}, 2, 0.05), std::invalid_argument);
  EXPECT_THROW(point_targets(DisplayGeometry{}, 9, 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::calibration
