// Test windows are windowed, without vsync (Xvfb has none), so frames cost only rendering.
#include "tests/stimulus/window_test_support.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <stdexcept>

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

stimulus::RgbImage x_screenshot() {
  Display* x = XOpenDisplay(nullptr);
  if (!x) throw std::runtime_error("x_screenshot: cannot open the X display");
  const Window root = DefaultRootWindow(x);
  XWindowAttributes a{};
  XGetWindowAttributes(x, root, &a);
  XImage* image = XGetImage(x, root, 0, 0, static_cast<unsigned>(a.width),
                            static_cast<unsigned>(a.height), AllPlanes, ZPixmap);
  stimulus::RgbImage out;
  if (image) {
    out.width = a.width;
    out.height = a.height;
    out.pixels.resize(static_cast<std::size_t>(a.width) * a.height * 3);
    std::uint8_t* p = out.pixels.data();
    for (int v = 0; v < a.height; ++v) {
      for (int u = 0; u < a.width; ++u, p += 3) {
        const unsigned long pixel = XGetPixel(image, u, v);  // 24-bit TrueColor: 0xRRGGBB
        p[0] = static_cast<std::uint8_t>(pixel >> 16);
        p[1] = static_cast<std::uint8_t>(pixel >> 8);
        p[2] = static_cast<std::uint8_t>(pixel);
      }
    }
    XDestroyImage(image);
  }
  XCloseDisplay(x);
  if (out.width == 0) throw std::runtime_error("x_screenshot: XGetImage failed");
  return out;
}

std::optional<std::array<int, 4>> ink_box(const stimulus::RgbImage& im, stimulus::Rgb bg) {
  int left = im.width, top = im.height, right = -1, bottom = -1;
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      const std::uint8_t* p = im.at(u, v);
      if (p[0] == bg.r && p[1] == bg.g && p[2] == bg.b) continue;
      left = std::min(left, u);
      right = std::max(right, u + 1);
      top = std::min(top, v);
      bottom = std::max(bottom, v + 1);
    }
  }
  if (right < 0) return std::nullopt;
  return std::array<int, 4>{left, top, right, bottom};
}

}  // namespace chaserig::testing
