// Minimum-jerk reach primitives: the 3-D reach and the speed pulse built on the shapes (which are
// inline in the header).
#include "fitting/min_jerk.hpp"

namespace chaserig::fitting {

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
