// The arm that reproduces a fingertip path (the paper drives a character's arm this way): shoulder,
// elbow, wrist and index fingertip posed by analytic inverse kinematics. The BVH export and the
// interactive character both pose their arm here.
#pragma once

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

struct ArmLengths {
  double upper_m = 0.32;  // shoulder to elbow
  double fore_m = 0.27;   // elbow to wrist
  double hand_m = 0.19;   // wrist to index fingertip
  double reach_m() const { return upper_m + fore_m + hand_m; }
};

struct ArmPose {
  Vec3 shoulder, elbow, wrist, fingertip;
  bool reached = true;  // false: the target was out of reach and the fingertip stops short of it
};

// Where the BVH export and the character put the shoulder unless told: in front of a display of
// this size, at its middle, 30 % of its height up and 45 cm out, from where the default arm
// reaches every corner of a 40-inch display.
Vec3 default_shoulder(double display_width_m, double display_height_m);

// The wrist is kept straight (the hand continues the forearm), so shoulder-elbow-fingertip is a
// two-link chain of upper and fore + hand, solved in closed form by the law of cosines. The elbow
// lies in the plane of the shoulder-target line and `pole`, on pole's side of the line (a right
// arm's elbow points out and down: pole (1, -1, 0)). A target farther than the reach, or nearer
// than |upper - (fore + hand)|, is clamped along the line to it and `reached` is false.
ArmPose solve_arm(const Vec3& shoulder, const ArmLengths& lengths, const Vec3& target,
                  const Vec3& pole);

}  // namespace chaserig::fitting
