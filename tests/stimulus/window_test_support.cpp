// Test windows are windowed, without vsync (Xvfb has none), so frames cost only rendering.
#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::testing {

std::unique_ptr<stimulus::GlWindow> open_test_window(int width_px, int height_px) {
  stimulus::WindowOptions o;
  o.width_px = width_px;
  o.height_px = height_px;
  o.vsync = false;
  return std::make_unique<stimulus::GlWindow>(o);
}

std::optional<Blob> find_colour(const stimulus::RgbImage& im, stimulus::Rgb c) {
  double su = 0, sv = 0;
  std::size_t n = 0;
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      const std::uint8_t* p = im.at(u, v);
      if (p[0] == c.r && p[1] == c.g && p[2] == c.b) {
        su += u + 0.5;
        sv += v + 0.5;
        ++n;
      }
    }
  }
  if (n == 0) return std::nullopt;
  return Blob{{su / static_cast<double>(n), sv / static_cast<double>(n)}, n};
}

}  // namespace chaserig::testing
