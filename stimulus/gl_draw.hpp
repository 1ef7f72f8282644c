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
// Upper-case text in a 5x7 dot font, `dot_px` per dot, top-left at (u, v); returns its width.
double draw_text(const char* text, double u_px, double v_px, double dot_px, Rgb colour);
double text_width_px(const char* text, double dot_px);

}  // namespace chaserig::stimulus
