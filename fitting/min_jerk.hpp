// Minimum-jerk reach primitives (Flash & Hogan 1985): the normalised position, velocity and
// acceleration shapes, and a reach in 3-D built from them. Everything in seconds and metres.
#pragma once

#include <algorithm>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

// Normalised shapes on tau in [0, 1]; outside that range the reach has not started or is done.
// Inline (Horner form; tau clamped so a reach is constant outside): the fits evaluate them for
// every sample of every trial pulse, where a call per sample cost a fifth of a fit's time.
inline double min_jerk_position_shape(double tau) {  // 10 tau^3 - 15 tau^4 + 6 tau^5, 0 -> 1
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}
inline double min_jerk_velocity_shape(double tau) {  // 30 tau^2 - 60 tau^3 + 30 tau^4, area 1
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  const double u = tau * (1.0 - tau);
  return 30.0 * u * u;
}
inline double min_jerk_acceleration_shape(double tau) {  // 60 tau - 180 tau^2 + 120 tau^3
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return tau * (60.0 + tau * (-180.0 + 120.0 * tau));
}

// One reach: from `start` by `displacement` over [onset_s, onset_s + duration_s].
struct MinJerkReach {
  double onset_s = 0.0;
  double duration_s = 1.0;
  Vec3 start{};
  Vec3 displacement{};

  double end_s() const { return onset_s + duration_s; }
  Vec3 end() const { return start + displacement; }
  // Position offset from `start` at time t (zero before onset, the displacement after the end).
  Vec3 offset_at(double t_s) const;
  Vec3 velocity_at(double t_s) const;
  Vec3 acceleration_at(double t_s) const;
  double peak_speed() const;  // 1.875 * |displacement| / duration, at mid-reach
};

// Speed pulse of a reach of `amplitude_m` (the bell of eq. 5): its area is the amplitude.
double min_jerk_speed(double t_s, double onset_s, double duration_s, double amplitude_m);

}  // namespace chaserig::fitting
