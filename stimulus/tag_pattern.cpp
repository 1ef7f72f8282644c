// Grid layout in whole modules (neighbouring white rings touch, leaving two white modules between
// black borders) and exact rendering: every module is module_px x module_px pixels, no blending.
#include "stimulus/tag_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "calibration/tag_family.hpp"
#include "calibration/tag_id_ranges.hpp"
#include "calibration/tag_render.hpp"

namespace chaserig::stimulus {

namespace {

constexpr int kMarginModules = 1;  // beyond the outer white rings

// The pattern is tag36h11, drawn from the family's own bitmaps by calibration's renderer.
const calibration::TagFamily& family() {
  static const calibration::TagFamily f(calibration::kPatternFamily);
  return f;
}
const int kTagBorderModules = family().border_modules();  // the square the detector reports
const int kTagTotalModules = family().total_modules();    // with the white ring

// Modules across `n` tags with their rings and the outer margin.
int span_modules(int n) { return n * kTagTotalModules + 2 * kMarginModules; }

void check_count(const std::optional<int>& n, const char* what) {
  if (n && (*n < 1 || *n > 1000)) {
    throw std::invalid_argument(std::string("pattern: ") + what + " must be in [1, 1000], got " +
                                std::to_string(*n));
  }
}

}  // namespace

TagPattern make_tag_grid(const calibration::DisplayGeometry& d, const TagGridOptions& o) {
  check_count(o.rows, "--rows");
  check_count(o.cols, "--cols");
  const double pitch_m = d.width_m / d.width_px;  // square pixels assumed for the module size
  int module_px = 0;
  if (o.tag_mm) {
    if (!(*o.tag_mm > 0.0)) throw std::invalid_argument("pattern: --tag-mm must be positive");
    module_px = static_cast<int>(std::lround(*o.tag_mm * 1e-3 / kTagBorderModules / pitch_m));
    if (module_px < 1) {
      throw std::invalid_argument("pattern: --tag-mm " + std::to_string(*o.tag_mm) +
                                  " is smaller than " + std::to_string(kTagBorderModules) +
                                  " pixels on this display");
    }
  }
  int rows = o.rows.value_or(0), cols = o.cols.value_or(0);
  if (module_px > 0) {
    // Known tag size: as many tags as fit where the count was not given.
    if (!o.rows) rows = (d.height_px / module_px - 2 * kMarginModules) / kTagTotalModules;
    if (!o.cols) cols = (d.width_px / module_px - 2 * kMarginModules) / kTagTotalModules;
  } else {
    if (!o.rows)
      rows = o.cols
                 ? std::max(
                       1, static_cast<int>(std::lround(*o.cols * double(d.height_px) / d.width_px)))
                 : 4;
    if (!o.cols) {
      cols = std::max(1, static_cast<int>(std::lround(rows * double(d.width_px) / d.height_px)));
    }
    module_px = std::min(d.width_px / span_modules(cols), d.height_px / span_modules(rows));
  }
  if (rows < 1 || cols < 1 || module_px < 1 || span_modules(cols) * module_px > d.width_px ||
      span_modules(rows) * module_px > d.height_px) {
    throw std::invalid_argument(
        "pattern: a grid of " + std::to_string(rows) + " x " + std::to_string(cols) + " tags" +
        (o.tag_mm ? " of " + std::to_string(*o.tag_mm) + " mm" : "") + " does not fit the " +
        std::to_string(d.width_px) + " x " + std::to_string(d.height_px) + " px display");
  }
  // Ids from kPatternIdEnd on are the printed board's (calibration/tag_id_ranges.hpp).
  if (o.first_id < 0 || o.first_id + rows * cols > calibration::kPatternIdEnd) {
    std::string why = "pattern: a grid of ";
    why += std::to_string(rows * cols);
    why += " tags needs ids ";
    why += std::to_string(o.first_id);
    why += "-";
    why += std::to_string(o.first_id + rows * cols - 1);
    why += ", but the pattern has ids 0-";
    why += std::to_string(calibration::kPatternIdEnd - 1);
    why += " (the rest are the printed board's); use fewer or larger tags";
    throw std::invalid_argument(why);
  }

  TagPattern p;
  p.display = d;
  p.image = GreyImage(d.width_px, d.height_px, 255);
  const int cell_px = kTagTotalModules * module_px;
  const int left0 = (d.width_px - cols * cell_px) / 2;
  const int top0 = (d.height_px - rows * cell_px) / 2;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      TagPlacement t;
      t.id = o.first_id + r * cols + c;
      t.left_px = left0 + c * cell_px;
      t.top_px = top0 + r * cell_px;
      t.module_px = module_px;
      const cv::Mat bitmap = calibration::tag_modules(family(), t.id);
      for (int v = 0; v < cell_px; ++v) {
        for (int u = 0; u < cell_px; ++u) {
          p.image.at(t.left_px + u, t.top_px + v) =
              bitmap.at<std::uint8_t>(v / module_px, u / module_px);
        }
      }
      // Edges of the black border in continuous pixels (pixel corners at integers).
      const double ring = (kTagTotalModules - kTagBorderModules) / 2 * module_px;
      const double l = t.left_px + ring, tp = t.top_px + ring;
      const double rt = l + kTagBorderModules * module_px, bt = tp + kTagBorderModules * module_px;
      const std::array<Point2, 4> edges = {Point2{l, bt}, Point2{rt, bt}, Point2{rt, tp},
                                           Point2{l, tp}};
      for (int k = 0; k < 4; ++k) {
        t.corners_px[k] = edges[k];
        t.corners_m[k] = d.m_from_px(edges[k][0], edges[k][1]);
      }
      p.tags.push_back(t);
    }
  }
  return p;
}

nlohmann::json layout_to_json(const TagPattern& p) {
  nlohmann::json tags = nlohmann::json::array();
  for (const auto& t : p.tags) {
    nlohmann::json px = nlohmann::json::array(), m = nlohmann::json::array();
    for (int k = 0; k < 4; ++k) {
      px.push_back({t.corners_px[k][0], t.corners_px[k][1]});
      m.push_back({t.corners_m[k][0], t.corners_m[k][1]});
    }
    tags.push_back({{"id", t.id}, {"corners_px", px}, {"corners_m", m}});
  }
  return {{"display", calibration::display_to_json(p.display)},
          {"family", calibration::kPatternFamily},
          {"tags", tags}};
}

}  // namespace chaserig::stimulus
