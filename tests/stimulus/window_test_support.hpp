// Helpers for the window tests: a small windowed presenter on the test's Xvfb, screenshots, and
// pixel measurements on read-back frames.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "acquisition/clock.hpp"
#include "stimulus/window_display.hpp"
#include "stimulus/window_presenter.hpp"

namespace chaserig::testing {

std::unique_ptr<stimulus::GlWindow> open_test_window(int width_px = 640, int height_px = 360);

// Centroid (continuous pixels, pixel corners at integers) and count of pixels of exactly
// `colour`; nullopt when there are none.
struct Blob {
  std::array<double, 2> centre_px;
  std::size_t pixels;
};
std::optional<Blob> find_colour(const stimulus::RgbImage& image, stimulus::Rgb colour);

// What the X server shows on its whole root window (the screen), as a user would see it.
stimulus::RgbImage x_screenshot();

// The box around every pixel that is not `background` (pixel corners at integers: left, top,
// right, bottom); nullopt when there is none.
std::optional<std::array<int, 4>> ink_box(const stimulus::RgbImage& image,
                                          stimulus::Rgb background);

}  // namespace chaserig::testing
