// Minimum-jerk reach primitives: polynomial shapes and the 3-D reach built on them.
// The polynomials are evaluated in Horner form; tau is clamped so a reach is constant outside.
#include "fitting/min_jerk.hpp"

#include <algorithm>

namespace chaserig::fitting {

double min_jerk_position_shape(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double min_jerk_velocity_shape(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  const double u = tau * (1.0 - tau);
  return 30.0 * u * u;
}

double min_jerk_acceleration_shape(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return tau * (60.0 + tau * (-180.0 + 120.0 * tau));
}

Vec3 MinJerkReach::offset_at(double t_s) const {
  return min_jerk_position_shape((t_s - onset_s) / duration_s) * displacement;
}

Vec3 MinJerkReach::velocity_at(double t_s) const {
  return (min_jerk_velocity_shape((t_s - onset_s) / duration_s) / duration_s) * displacement;
}

Vec3 MinJerkReach::acceleration_at(double t_s) const {
  const double k = min_jerk_acceleration_shape((t_s - onset_s) / duration_s);
  return (k / (duration_s * duration_s)) * displacement;
}

double MinJerkReach::peak_speed() const { return 1.875 * norm(displacement) / duration_s; }

double min_jerk_speed(double t_s, double onset_s, double duration_s, double amplitude_m) {
  return amplitude_m * min_jerk_velocity_shape((t_s - onset_s) / duration_s) / duration_s;
}

}  // namespace chaserig::fitting
