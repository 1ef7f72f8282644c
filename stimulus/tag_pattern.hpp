// The calibration pattern: a grid of tag36h11 markers at whole-pixel positions on the display,
// its exact image (what the presenter shows and `chaserig pattern` writes) and its layout JSON.
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "calibration/display_geometry.hpp"
#include "stimulus/image.hpp"

namespace chaserig::stimulus {

using Point2 = std::array<double, 2>;

// Unset fields are chosen so the grid fills the display: 4 rows, as many columns as keep the
// cells square, and the largest whole-pixel module that fits.
struct TagGridOptions {
  std::optional<int> rows, cols;
  std::optional<double> tag_mm;  // edge of the black-border square (what the detector sees)
  int first_id = 0;
};

struct TagPlacement {
  int id = 0;
  int left_px = 0, top_px = 0;  // top-left pixel of the bitmap (white ring included)
  int module_px = 0;
  // Black-border square corners in libapriltag's order (bottom-left, bottom-right, top-right,
  // top-left of the upright tag). corners_px are continuous display pixels, as everywhere in
  // ChaseRig and in libapriltag's own reports: (0, 0) is the top-left corner of the top-left
  // pixel (calibration's detector, in OpenCV's convention, reports 0.5 less). corners_m: the
  // screen frame.
  std::array<Point2, 4> corners_px;
  std::array<Point2, 4> corners_m;
};

struct TagPattern {
  calibration::DisplayGeometry display;
  std::vector<TagPlacement> tags;
  GreyImage image;  // display.width_px x display.height_px, white with the tags drawn in
};

// Throws std::invalid_argument naming the option when the grid does not fit the display.
TagPattern make_tag_grid(const calibration::DisplayGeometry& display,
                         const TagGridOptions& options);

// {"display": {...}, "family": "tag36h11", "tags": [{"id", "corners_px", "corners_m"}]}
nlohmann::json layout_to_json(const TagPattern& pattern);

}  // namespace chaserig::stimulus
