// Drawing primitives for the stimulus window in window pixels (origin top-left, v down, pixel
// corners at integers), with legacy OpenGL: the scenes are a few shapes, so simplicity wins.
#pragma once

#include <array>

#include "stimulus/colour.hpp"
#include "stimulus/image.hpp"

namespace chaserig::stimulus {

// Sets the viewport and a projection where one unit is one pixel; call once per frame.
void begin_frame(int width_px, int height_px, Rgb background);
// A disc of radius r centred at (u, v); pixels whose centres fall inside are filled.
void fill_disc(double u_px, double v_px, double radius_px, Rgb colour);
void fill_ring(double u_px, double v_px, double inner_px, double outer_px, Rgb colour);
void fill_rect(double left_px, double top_px, double right_px, double bottom_px, Rgb colour);
// A bar of width w from a to b (an arm link).
void fill_bar(std::array<double, 2> a_px, std::array<double, 2> b_px, double width_px, Rgb colour);
// A grey image 1:1 at the top-left corner, pixel for pixel (a calibration pattern).
void draw_grey_image(const GreyImage& image);

// A coverage image (text) kept in a texture, so a frame that shows it only draws one quad. The
// window's context must be current when it is made, drawn and destroyed.
class CoverageTexture {
 public:
  explicit CoverageTexture(const GreyImage& coverage);
  ~CoverageTexture();
  CoverageTexture(const CoverageTexture&) = delete;
  CoverageTexture& operator=(const CoverageTexture&) = delete;
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  // `colour` blended over the frame by coverage, top-left at whole pixel (u, v), 1:1.
  void draw(int u_px, int v_px, Rgb colour) const;

 private:
  unsigned texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace chaserig::stimulus
