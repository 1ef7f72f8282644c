// A session as BVH: an arm (shoulder, elbow, wrist, index fingertip end site) posed by the
// project's arm IK so that its fingertip follows the session's path, frame by frame.
#pragma once

#include <string>

#include "experiments/resampled_path.hpp"
#include "fitting/arm_ik.hpp"

namespace chaserig::experiments {

struct BvhArm {
  fitting::ArmLengths lengths;
  Vec3 shoulder_m{};          // screen frame
  Vec3 pole{1.0, -1.0, 0.0};  // where the elbow points (fitting::solve_arm)
};

// Offsets in centimetres in the screen frame's axes (X right, Y up, Z toward the subject), the
// rest pose hanging along -Y. The root (Shoulder) has OFFSET 0 and its position channels hold
// the shoulder, so readers that add the channels to the offset and readers that take them as
// absolute agree. Rotations are Z, X, Y channels (R = Rz Rx Ry, degrees). The fingertip end
// site's world position is the path times 100 in every frame where the path is valid; an invalid
// frame holds the pose of the last valid one (the first valid one before it). Throws InputError
// (naming `where`) when the path leaves the arm's reach, or has no valid frame.
std::string bvh_text(const ResampledPath& path, const BvhArm& arm, const std::string& where);

}  // namespace chaserig::experiments
