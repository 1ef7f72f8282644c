// AprilTag tag36h11 bitmaps from libapriltag's own family (apriltag_to_image), so drawn tags
// decode with the same library. Stimulus-local until calibration's renderer is on main.
#pragma once

#include "stimulus/image.hpp"

namespace chaserig::stimulus {

// tag36h11: the detector reports the corners of the 8-module black-border square; the bitmap is
// 10 modules wide with a one-module white ring around it.
inline constexpr int kTagBorderModules = 8;
inline constexpr int kTagTotalModules = 10;

int tag36h11_code_count();
// One pixel per module, upright as apriltag_to_image draws it; throws std::out_of_range for an
// id outside the family.
GreyImage tag36h11_bitmap(int id);

}  // namespace chaserig::stimulus
