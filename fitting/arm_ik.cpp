// Closed-form two-link inverse kinematics with a straight wrist and a pole vector for the elbow.
#include "fitting/arm_ik.hpp"

#include <algorithm>
#include <cmath>

namespace chaserig::fitting {

namespace {
Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }
}  // namespace

Vec3 default_shoulder(double display_width_m, double display_height_m) {
  return {display_width_m / 2.0, 0.3 * display_height_m, 0.45};
}

ArmPose solve_arm(const Vec3& shoulder, const ArmLengths& len, const Vec3& target,
                  const Vec3& pole) {
  const double l1 = len.upper_m;
  const double l2 = len.fore_m + len.hand_m;
  const Vec3 to_target = target - shoulder;
  const double distance = norm(to_target);
  // A hair inside the limits keeps the elbow's height well defined (not a square root of < 0).
  const double lo = std::abs(l1 - l2) + 1e-9, hi = l1 + l2 - 1e-9;
  const double d = std::clamp(distance, lo, hi);
  ArmPose p;
  p.reached = distance >= lo && distance <= hi;
  const Vec3 dir = distance > 0.0 ? unit(to_target) : Vec3{0.0, -1.0, 0.0};
  // The pole's part across the line; a pole along the line falls back on any perpendicular.
  Vec3 across = pole - dot(pole, dir) * dir;
  if (norm(across) < 1e-9 * std::max(1.0, norm(pole))) {
    const Vec3 other = std::abs(dir[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    across = other - dot(other, dir) * dir;
  }
  across = unit(across);
  const double along = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
  const double height = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  p.shoulder = shoulder;
  p.fingertip = shoulder + d * dir;
  p.elbow = shoulder + along * dir + height * across;
  p.wrist = p.elbow + (len.fore_m / l2) * (p.fingertip - p.elbow);
  return p;
}

}  // namespace chaserig::fitting
