// Draws AprilTags from the family's own bitmaps (apriltag_to_image), at any size and sub-pixel
// position, with exact area coverage so that drawn edges sit where the layout says they are.
#pragma once

#include <opencv2/core.hpp>

#include "calibration/tag_family.hpp"

namespace chaserig::calibration {

// The family's bitmap of tag `id`: total_modules() x total_modules(), CV_8UC1, 0 black, 255
// white, upright as apriltag_to_image draws it. Throws std::out_of_range for an id not in the
// family.
cv::Mat tag_modules(const TagFamily& family, int id);

// Draws tag `id` on a CV_8UC1 canvas so that its black-border square (border_modules() wide) has
// its top-left corner at (left_px, top_px) and edge tag_px, in continuous pixel coordinates (pixel
// (i, j) spans [i, i+1] x [j, j+1], as in PatternLayout). The quiet ring outside the border is
// drawn too. Pixels partly covered are area-weighted blends with the canvas.
void draw_tag(cv::Mat& canvas, const TagFamily& family, int id, double left_px, double top_px,
              double tag_px);

}  // namespace chaserig::calibration
