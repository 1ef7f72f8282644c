// Area-coverage rasterising of a tag's module grid: modules are axis-aligned squares, so each
// pixel's value is a separable sum of its x and y overlaps with the module rows and columns.
#include "calibration/tag_render.hpp"

#include <apriltag.h>
#include <common/image_u8.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace chaserig::calibration {
namespace {

struct Overlap {
  int module;
  double weight;  // fraction of the pixel's extent covered by this module
};

// For each pixel index in [first, last], its overlaps with modules [start + m*size, +size).
std::vector<std::vector<Overlap>> overlaps(int first, int last, double start, double size,
                                           int modules) {
  std::vector<std::vector<Overlap>> out(static_cast<size_t>(last - first + 1));
  for (int p = first; p <= last; ++p) {
    const double lo = p;
    const double hi = p + 1.0;
    const int m_lo = std::max(0, static_cast<int>(std::floor((lo - start) / size)));
    const int m_hi = std::min(modules - 1, static_cast<int>(std::floor((hi - start) / size)));
    for (int m = m_lo; m <= m_hi; ++m) {
      const double a = std::max(lo, start + m * size);
      const double b = std::min(hi, start + (m + 1) * size);
      if (b > a) out[static_cast<size_t>(p - first)].push_back({m, b - a});
    }
  }
  return out;
}

}  // namespace

cv::Mat tag_modules(const TagFamily& family, int id) {
  if (id < 0 || id >= family.code_count()) {
    throw std::out_of_range("tag id " + std::to_string(id) + " is not in " + family.name() +
                            " (0.." + std::to_string(family.code_count() - 1) + ")");
  }
  image_u8_t* image = apriltag_to_image(family.raw(), id);
  cv::Mat modules(image->height, image->width, CV_8UC1);
  for (int row = 0; row < image->height; ++row) {
    std::copy_n(image->buf + row * image->stride, image->width, modules.ptr<uint8_t>(row));
  }
  image_u8_destroy(image);
  return modules;
}

void draw_tag(cv::Mat& canvas, const TagFamily& family, int id, double left_px, double top_px,
              double tag_px) {
  if (canvas.type() != CV_8UC1) throw std::invalid_argument("draw_tag needs a CV_8UC1 canvas");
  if (!(tag_px > 0)) throw std::invalid_argument("draw_tag needs a positive tag size");
  const cv::Mat modules = tag_modules(family, id);
  const int total = family.total_modules();
  const double module_px = tag_px / family.border_modules();
  const double ring_px = 0.5 * (total - family.border_modules()) * module_px;
  const double x0 = left_px - ring_px;
  const double y0 = top_px - ring_px;
  const double extent = total * module_px;

  const int u_first = std::max(0, static_cast<int>(std::floor(x0)));
  const int u_last = std::min(canvas.cols - 1, static_cast<int>(std::ceil(x0 + extent)) - 1);
  const int v_first = std::max(0, static_cast<int>(std::floor(y0)));
  const int v_last = std::min(canvas.rows - 1, static_cast<int>(std::ceil(y0 + extent)) - 1);
  if (u_first > u_last || v_first > v_last) return;
  const auto cols = overlaps(u_first, u_last, x0, module_px, total);
  const auto rows = overlaps(v_first, v_last, y0, module_px, total);

  for (int v = v_first; v <= v_last; ++v) {
    auto* line = canvas.ptr<uint8_t>(v);
    for (int u = u_first; u <= u_last; ++u) {
      double covered = 0.0;
      double sum = 0.0;
      for (const auto& ry : rows[static_cast<size_t>(v - v_first)]) {
        const auto* module_row = modules.ptr<uint8_t>(ry.module);
        for (const auto& rx : cols[static_cast<size_t>(u - u_first)]) {
          const double w = ry.weight * rx.weight;
          covered += w;
          sum += w * module_row[rx.module];
        }
      }
      if (covered <= 0.0) continue;
      const double value = sum + (1.0 - covered) * line[u];
      line[u] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
}

}  // namespace chaserig::calibration
