// Where AprilTags sit on a display (or a printed board): each tag's id and four corners in pixels
// and in screen metres. The presenter draws from a layout; calibration matches detections to it.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/display_geometry.hpp"
#include "calibration/tag_family.hpp"

namespace chaserig::calibration {

using Point2 = std::array<double, 2>;

// One tag: corners in libapriltag's order (see TagDetection: bottom-left, bottom-right, top-right,
// top-left of the black-border square as seen upright), corners_px in DisplayGeometry's
// continuous convention (libapriltag's own, so a raw apriltag_detector_detect on the image returns
// them directly; TagDetection's OpenCV-convention corners are 0.5 px smaller).
struct TagPlacement {
  int id = 0;
  std::array<Point2, 4> corners_px;
  std::array<Point2, 4> corners_m;
};

struct PatternLayout {
  DisplayGeometry display;
  std::string family = "tag36h11";
  std::vector<TagPlacement> tags;

  // The tag with this id, or nullptr.
  const TagPlacement* find(int id) const;
};

// A tag drawn upright with its black-border square's top-left pixel at integer (left, top) and
// edge tag_px pixels (whole pixels, so the presenter's drawing is crisp): corners_px are then
// (left, top + tag_px), (left + tag_px, top + tag_px), (left + tag_px, top), (left, top).
TagPlacement place_tag(const DisplayGeometry& display, int id, int left, int top, int tag_px);

// A grid of rows x cols tags, ids first_id.. in row-major order from the top-left.
struct GridSpec {
  int rows = 0;
  int cols = 0;
  int tag_px = 0;   // black-border edge; a multiple of the family's border_modules() draws crisply
  int gap_px = -1;  // between neighbouring black borders; -1: tag_px / 4
  int left = -1;    // top-left pixel of the first tag's border; -1: centre the grid
  int top = -1;
  int first_id = 0;
};

// Throws std::invalid_argument (naming the field) when the grid does not fit, the gap leaves no
// quiet zone for the family, or an id is outside the family.
PatternLayout layout_grid(const DisplayGeometry& display, const TagFamily& family,
                          const GridSpec& grid);

// The largest crisp grid of rows x cols filling the display with `margin_px` around it.
GridSpec fill_grid(const DisplayGeometry& display, const TagFamily& family, int rows, int cols,
                   int margin_px);

// The layout's image: white, each tag drawn from its corners (axis-aligned placements only).
cv::Mat render_layout(const PatternLayout& layout);

}  // namespace chaserig::calibration
