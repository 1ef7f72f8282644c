// The simulated tracker's capture frame: its origin maps to zero, its axes are the rotated screen
// axes, and distances are kept.
#include "acquisition/sim/capture_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace chaserig::acquisition {
namespace {

TEST(CaptureFrame, IdentityByDefault) {
  const Vec3 p = CaptureFrame().from_screen({0.1, 0.2, 0.3});
  EXPECT_DOUBLE_EQ(p[0], 0.1);
  EXPECT_DOUBLE_EQ(p[1], 0.2);
  EXPECT_DOUBLE_EQ(p[2], 0.3);
}

TEST(CaptureFrame, OriginAndAxesFollowTheRotationOrder) {
  // Rotated 90 degrees about z: the capture x axis points along the screen's y.
  const CaptureFrame turned({1.0, 2.0, 3.0}, 0.0, 0.0, M_PI / 2);
  const Vec3 origin = turned.from_screen({1.0, 2.0, 3.0});
  for (double c : origin) EXPECT_NEAR(c, 0.0, 1e-15);
  const Vec3 along_y = turned.from_screen({1.0, 2.5, 3.0});
  EXPECT_NEAR(along_y[0], 0.5, 1e-12);
  EXPECT_NEAR(along_y[1], 0.0, 1e-12);
  // x first, then z: the screen z axis is the capture y axis after Rx(90) then Rz(90).
  const CaptureFrame both({0, 0, 0}, M_PI / 2, 0.0, M_PI / 2);
  const Vec3 z = both.from_screen({0, 0, 1});
  EXPECT_NEAR(z[0], 0.0, 1e-12);
  EXPECT_NEAR(z[1], 1.0, 1e-12);
  EXPECT_NEAR(z[2], 0.0, 1e-12);
}

TEST(CaptureFrame, KeepsDistances) {
  const CaptureFrame f({0.3, -0.2, 0.7}, 0.4, -0.2, 1.1);
  const Vec3 a = f.from_screen({0.1, 0.2, 0.0}), b = f.from_screen({0.5, -0.1, 0.2});
  EXPECT_NEAR(norm(a - b), std::sqrt(0.16 + 0.09 + 0.04), 1e-12);
}

}  // namespace
}  // namespace chaserig::acquisition
