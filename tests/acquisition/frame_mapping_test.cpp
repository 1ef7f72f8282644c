// The capture-to-screen mapping: points through the affine map, orientations through its
// rotation with the scale divided out.
#include "acquisition/frame_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace chaserig::acquisition {
namespace {

TEST(FrameMapping, RotatesOrientationsByTheMappingsRotation) {
  // 90 degrees about z, scaled by 2: the identity orientation becomes that rotation.
  FrameMapping m;
  m.m = {{{0, -2, 0, 1}, {2, 0, 0, 2}, {0, 0, 2, 3}}};
  const auto p = m.point({1, 0, 0});
  EXPECT_DOUBLE_EQ(p[0], 1);
  EXPECT_DOUBLE_EQ(p[1], 4);
  EXPECT_DOUBLE_EQ(p[2], 3);
  const auto q = m.orientation({1, 0, 0, 0});
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[1], 0, 1e-12);
  EXPECT_NEAR(q[2], 0, 1e-12);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
  // A half turn about x (the trace is negative: the other branch) applied after 90 about z.
  FrameMapping flip;
  flip.m = {{{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}}};
  const auto r = flip.orientation(q);
  EXPECT_NEAR(r[0], 0, 1e-12);
  EXPECT_NEAR(r[1], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::abs(r[2]), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r[3], 0, 1e-12);
}

}  // namespace
}  // namespace chaserig::acquisition
