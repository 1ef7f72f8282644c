// Builds tag grids on a display and renders a layout.
#include "calibration/pattern_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "calibration/tag_render.hpp"

namespace chaserig::calibration {

const TagPlacement* PatternLayout::find(int id) const {
  for (const auto& tag : tags) {
    if (tag.id == id) return &tag;
  }
  return nullptr;
}

TagPlacement place_tag(const DisplayGeometry& display, int id, int left, int top, int tag_px) {
  const double l = left;
  const double t = top;
  const double r = l + tag_px;
  const double b = t + tag_px;
  TagPlacement tag;
  tag.id = id;
  tag.corners_px = {Point2{l, b}, Point2{r, b}, Point2{r, t}, Point2{l, t}};
  for (size_t k = 0; k < 4; ++k)
    tag.corners_m[k] = display.m_from_px(tag.corners_px[k][0], tag.corners_px[k][1]);
  return tag;
}

PatternLayout layout_grid(const DisplayGeometry& display, const TagFamily& family,
                          const GridSpec& grid) {
  if (display.width_px <= 0 || display.height_px <= 0 || !(display.width_m > 0) ||
      !(display.height_m > 0)) {
    throw std::invalid_argument("display geometry must have positive pixel and metre sizes");
  }
  if (grid.rows < 1 || grid.cols < 1)
    throw std::invalid_argument("grid rows and cols must be >= 1");
  if (grid.tag_px < family.border_modules()) {
    throw std::invalid_argument("grid tag_px must be at least " +
                                std::to_string(family.border_modules()) + " for " + family.name());
  }
  const int gap = grid.gap_px < 0 ? grid.tag_px / 4 : grid.gap_px;
  const int ring_modules = family.total_modules() - family.border_modules();
  const int min_gap = static_cast<int>(
      std::ceil(static_cast<double>(ring_modules * grid.tag_px) / family.border_modules()));
  if (gap < std::max(min_gap, 1)) {
    throw std::invalid_argument("grid gap_px " + std::to_string(gap) + " leaves no quiet zone; " +
                                family.name() + " at tag_px " + std::to_string(grid.tag_px) +
                                " needs >= " + std::to_string(std::max(min_gap, 1)));
  }
  const int width = grid.cols * grid.tag_px + (grid.cols - 1) * gap;
  const int height = grid.rows * grid.tag_px + (grid.rows - 1) * gap;
  const int left = grid.left < 0 ? (display.width_px - width) / 2 : grid.left;
  const int top = grid.top < 0 ? (display.height_px - height) / 2 : grid.top;
  if (left < 0 || top < 0 || left + width > display.width_px || top + height > display.height_px) {
    throw std::invalid_argument("a " + std::to_string(grid.rows) + "x" + std::to_string(grid.cols) +
                                " grid of " + std::to_string(grid.tag_px) +
                                " px tags does not fit " + std::to_string(display.width_px) + "x" +
                                std::to_string(display.height_px) + " px");
  }
  const int last_id = grid.first_id + grid.rows * grid.cols - 1;
  if (grid.first_id < 0 || last_id >= family.code_count()) {
    throw std::invalid_argument("grid ids " + std::to_string(grid.first_id) + ".." +
                                std::to_string(last_id) + " are not all in " + family.name());
  }
  PatternLayout layout;
  layout.display = display;
  layout.family = family.name();
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      layout.tags.push_back(place_tag(display, grid.first_id + r * grid.cols + c,
                                      left + c * (grid.tag_px + gap), top + r * (grid.tag_px + gap),
                                      grid.tag_px));
    }
  }
  return layout;
}

GridSpec fill_grid(const DisplayGeometry& display, const TagFamily& family, int rows, int cols,
                   int margin_px) {
  // Tag and gap in whole modules (tag = border modules, gap = 2 modules) keep the drawing crisp.
  const int border = family.border_modules();
  const int gap_modules = std::max(2, family.total_modules() - border);
  const int unit_w = cols * border + (cols - 1) * gap_modules;
  const int unit_h = rows * border + (rows - 1) * gap_modules;
  const int module_px = std::min((display.width_px - 2 * margin_px) / unit_w,
                                 (display.height_px - 2 * margin_px) / unit_h);
  if (module_px < 1) {
    throw std::invalid_argument("a " + std::to_string(rows) + "x" + std::to_string(cols) +
                                " grid does not fit the display");
  }
  GridSpec grid;
  grid.rows = rows;
  grid.cols = cols;
  grid.tag_px = module_px * border;
  grid.gap_px = module_px * gap_modules;
  return grid;
}

cv::Mat render_layout(const PatternLayout& layout) {
  const TagFamily family(layout.family);
  cv::Mat image(layout.display.height_px, layout.display.width_px, CV_8UC1, cv::Scalar(255));
  for (const auto& tag : layout.tags) {
    double left = tag.corners_px[0][0];
    double top = tag.corners_px[0][1];
    double right = left;
    double bottom = top;
    for (const auto& p : tag.corners_px) {
      left = std::min(left, p[0]);
      right = std::max(right, p[0]);
      top = std::min(top, p[1]);
      bottom = std::max(bottom, p[1]);
    }
    draw_tag(image, family, tag.id, left, top, right - left);
  }
  return image;
}

}  // namespace chaserig::calibration
