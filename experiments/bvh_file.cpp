// Writing BVH: the hierarchy of a three-segment arm and, per frame, the joint rotations that
// carry each segment from the rest pose onto the IK's pose.
#include "experiments/bvh_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fitting/core/errors.hpp"

namespace chaserig::experiments {

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;  // [row][column]

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }

// A segment's orientation: its local -Y along the segment (the rest pose hangs down), local X
// the elbow's hinge axis, so upper arm and forearm differ by a rotation about X alone.
Mat3 segment_frame(const Vec3& along, const Vec3& hinge) {
  const Vec3 y = -1.0 * unit(along);
  const Vec3 x = unit(hinge);
  const Vec3 z = cross(x, y);
  Mat3 m{};
  for (int r = 0; r < 3; ++r) {
    m[r][0] = x[r];
    m[r][1] = y[r];
    m[r][2] = z[r];
  }
  return m;
}

Mat3 transpose_times(const Mat3& a, const Mat3& b) {  // a^T b
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[r][c] += a[k][r] * b[k][c];
  return m;
}

// R = Rz(a) Rx(b) Ry(c): R[2][1] = sin b, R[0][1] = -sin a cos b, R[1][1] = cos a cos b,
// R[2][0] = -cos b sin c, R[2][2] = cos b cos c. Degrees, in channel order Z, X, Y.
std::array<double, 3> zxy_degrees(const Mat3& r) {
  constexpr double deg = 180.0 / std::numbers::pi;
  const double b = std::asin(std::clamp(r[2][1], -1.0, 1.0));
  double a, c;
  if (std::abs(r[2][1]) < 1.0 - 1e-12) {
    a = std::atan2(-r[0][1], r[1][1]);
    c = std::atan2(-r[2][0], r[2][2]);
  } else {  // gimbal lock: only a + c (or a - c) is defined; put it all in a
    a = std::atan2(r[1][0], r[0][0]);
    c = 0.0;
  }
  return {a * deg, b * deg, c * deg};
}

void put(std::string& out, const char* format, double a, double b, double c) {
  char s[128];
  std::snprintf(s, sizeof s, format, a, b, c);
  out += s;
}

}  // namespace

std::string bvh_text(const ResampledPath& path, const BvhArm& arm, const std::string& where) {
  std::size_t first_valid = 0;
  while (first_valid < path.frames() && !path.valid[first_valid]) ++first_valid;
  if (first_valid == path.frames()) throw InputError(where + ": no valid sample to pose the arm");

  const auto& len = arm.lengths;
  std::string out = "HIERARCHY\nROOT Shoulder\n{\n  OFFSET 0.000000 0.000000 0.000000\n";
  out += "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  out += "  JOINT Elbow\n  {\n";
  put(out, "    OFFSET %.6f %.6f %.6f\n", 0.0, -100.0 * len.upper_m, 0.0);
  out += "    CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT Wrist\n    {\n";
  put(out, "      OFFSET %.6f %.6f %.6f\n", 0.0, -100.0 * len.fore_m, 0.0);
  out += "      CHANNELS 3 Zrotation Xrotation Yrotation\n      End Site\n      {\n";
  put(out, "        OFFSET %.6f %.6f %.6f\n", 0.0, -100.0 * len.hand_m, 0.0);
  out += "      }\n    }\n  }\n}\nMOTION\n";
  out += "Frames: " + std::to_string(path.frames()) + "\n";
  char frame_time[64];
  std::snprintf(frame_time, sizeof frame_time, "Frame Time: %.9f\n", 1.0 / path.rate_hz);
  out += frame_time;

  Vec3 target = path.position_m[first_valid];
  for (std::size_t k = 0; k < path.frames(); ++k) {
    if (path.valid[k]) target = path.position_m[k];
    const fitting::ArmPose pose = fitting::solve_arm(arm.shoulder_m, len, target, arm.pole);
    if (!pose.reached) {
      char m[200];
      std::snprintf(m, sizeof m,
                    ": frame %zu (%.3f s): the fingertip is %.0f mm from the shoulder, outside "
                    "the arm's reach (%.0f to %.0f mm); set --shoulder-mm or the arm lengths",
                    k, static_cast<double>(k) / path.rate_hz, 1e3 * norm(target - arm.shoulder_m),
                    1e3 * std::abs(len.upper_m - len.fore_m - len.hand_m), 1e3 * len.reach_m());
      throw InputError(where + m);
    }
    const Vec3 upper = pose.elbow - pose.shoulder;
    const Vec3 fore = pose.fingertip - pose.elbow;
    Vec3 hinge = cross(upper, fore);
    // A straight elbow has no hinge from the pose: any axis across the arm serves.
    if (norm(hinge) < 1e-12)
      hinge = cross(upper, std::abs(upper[0]) < 0.9 * norm(upper) ? Vec3{1.0, 0.0, 0.0}
                                                                  : Vec3{0.0, 1.0, 0.0});
    const Mat3 g_upper = segment_frame(upper, hinge);
    const Mat3 g_fore = segment_frame(fore, hinge);
    const auto shoulder = zxy_degrees(g_upper);
    const auto elbow = zxy_degrees(transpose_times(g_upper, g_fore));
    put(out, "%.6f %.6f %.6f", 100.0 * arm.shoulder_m[0], 100.0 * arm.shoulder_m[1],
        100.0 * arm.shoulder_m[2]);
    put(out, " %.6f %.6f %.6f", shoulder[0], shoulder[1], shoulder[2]);
    put(out, " %.6f %.6f %.6f", elbow[0], elbow[1], elbow[2]);
    out += " 0.000000 0.000000 0.000000\n";  // the wrist is straight
  }
  return out;
}

}  // namespace chaserig::experiments
