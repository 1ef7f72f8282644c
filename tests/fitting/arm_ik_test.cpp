// The arm IK shared by the BVH export and the character: segment lengths kept, the fingertip on
// every reachable target, the elbow on the pole's side, and unreachable targets reported.
#include "fitting/arm_ik.hpp"

#include <gtest/gtest.h>

namespace chaserig::fitting {
namespace {

TEST(ArmIk, KeepsLengthsReachesTheTargetAndBendsTowardThePole) {
  const ArmLengths len;
  const Vec3 shoulder = default_shoulder(0.885, 0.498);
  const Vec3 pole{1.0, -1.0, 0.0};
  // The corners and centre of a 40-inch display, 2 cm out: all within the default arm's reach.
  for (const Vec3 t : {Vec3{0.0, 0.0, 0.02}, Vec3{0.885, 0.0, 0.02}, Vec3{0.0, 0.498, 0.02},
                       Vec3{0.885, 0.498, 0.02}, Vec3{0.44, 0.25, 0.02}}) {
    const ArmPose p = solve_arm(shoulder, len, t, pole);
    EXPECT_TRUE(p.reached);
    EXPECT_NEAR(norm(p.elbow - p.shoulder), len.upper_m, 1e-12);
    EXPECT_NEAR(norm(p.wrist - p.elbow), len.fore_m, 1e-12);
    EXPECT_NEAR(norm(p.fingertip - p.wrist), len.hand_m, 1e-12);
    EXPECT_NEAR(norm(p.fingertip - t), 0.0, 1e-12);
    // The wrist is straight: elbow, wrist and fingertip on one line.
    const Vec3 fore = p.wrist - p.elbow, hand = p.fingertip - p.wrist;
    EXPECT_NEAR(dot(fore, hand), norm(fore) * norm(hand), 1e-12);
    // The elbow leaves the shoulder-target line toward the pole.
    const Vec3 dir = (1.0 / norm(t - shoulder)) * (t - shoulder);
    const Vec3 off = (p.elbow - shoulder) - dot(p.elbow - shoulder, dir) * dir;
    EXPECT_GT(dot(off, pole), 0.0);
  }
}

TEST(ArmIk, UnreachableTargetsStopShortAlongTheLine) {
  const ArmLengths len;
  const Vec3 s{0.0, 0.0, 0.0};
  const ArmPose far = solve_arm(s, len, {2.0, 0.0, 0.0}, {0.0, -1.0, 0.0});
  EXPECT_FALSE(far.reached);
  EXPECT_NEAR(far.fingertip[0], len.reach_m(), 1e-6);
  const ArmPose near = solve_arm(s, len, {0.01, 0.0, 0.0}, {0.0, -1.0, 0.0});
  EXPECT_FALSE(near.reached);  // closer than |upper - (fore + hand)|
  // A pole along the line still gives an elbow off it.
  const ArmPose along = solve_arm(s, len, {0.5, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_TRUE(along.reached);
  EXPECT_NEAR(norm(along.elbow - s), len.upper_m, 1e-12);
}

}  // namespace
}  // namespace chaserig::fitting
