// Minimum-jerk identities: the speed pulse's area is the distance, the reach starts and ends at
// rest, and position, velocity and acceleration are consistent derivatives of one another.
#include "fitting/min_jerk.hpp"

#include <gtest/gtest.h>

namespace chaserig::fitting {
namespace {

TEST(MinJerk, SpeedPulseAreaIsDistance) {
  const double onset = 0.3, duration = 0.47, amplitude = 0.2134;
  const int n = 20000;
  double area = 0.0;
  const double dt = duration / n;
  for (int i = 0; i < n; ++i)
    area += min_jerk_speed(onset + (i + 0.5) * dt, onset, duration, amplitude) * dt;
  EXPECT_NEAR(area, amplitude, 1e-9);
}

TEST(MinJerk, RestAtBothEnds) {
  MinJerkReach r{0.5, 0.4, {0.1, 0.2, 0.0}, {0.3, -0.1, 0.02}};
  for (double t : {r.onset_s, r.end_s()}) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(r.velocity_at(t)[k], 0.0, 1e-12);
      EXPECT_NEAR(r.acceleration_at(t)[k], 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(r.offset_at(r.onset_s)[0], 0.0, 1e-15);
  EXPECT_NEAR(r.offset_at(r.end_s())[0], 0.3, 1e-15);
  EXPECT_NEAR(r.offset_at(r.end_s() + 1.0)[1], -0.1, 1e-15);
  EXPECT_NEAR(r.offset_at(r.onset_s - 1.0)[1], 0.0, 1e-15);
}

TEST(MinJerk, DerivativesAreConsistent) {
  MinJerkReach r{0.0, 0.6, {}, {0.25, 0.1, -0.05}};
  const double h = 1e-6;
  for (double t = 0.05; t < 0.6; t += 0.05) {
    for (int k = 0; k < 3; ++k) {
      const double dv = (r.offset_at(t + h)[k] - r.offset_at(t - h)[k]) / (2 * h);
      const double da = (r.velocity_at(t + h)[k] - r.velocity_at(t - h)[k]) / (2 * h);
      EXPECT_NEAR(dv, r.velocity_at(t)[k], 1e-7);
      EXPECT_NEAR(da, r.acceleration_at(t)[k], 1e-5);
    }
  }
}

TEST(MinJerk, PeakSpeedAtMidReach) {
  MinJerkReach r{1.0, 0.5, {}, {0.3, 0.4, 0.0}};
  EXPECT_NEAR(norm(r.velocity_at(1.25)), r.peak_speed(), 1e-12);
  EXPECT_NEAR(r.peak_speed(), 1.875 * 0.5 / 0.5, 1e-12);
}

}  // namespace
}  // namespace chaserig::fitting
