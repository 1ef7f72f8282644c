// Fixed-function OpenGL with an orthographic pixel projection; discs are 256-sided fans, which
// stay within a hundredth of a pixel of the true circle for any radius on a 4K display.
#include "stimulus/gl_draw.hpp"

#include <GL/gl.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace chaserig::stimulus {

namespace {

constexpr int kDiscSides = 256;

void set_colour(Rgb c) { glColor3ub(c.r, c.g, c.b); }

// 5x7 glyphs, one byte per row from the top, bit 4 the leftmost dot.
struct Glyph {
  char c;
  std::uint8_t rows[7];
};
constexpr Glyph kGlyphs[] = {
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
};

const Glyph* find_glyph(char c) {
  for (const Glyph& g : kGlyphs) {
    if (g.c == c) return &g;
  }
  return nullptr;  // space and anything unknown draw nothing
}

}  // namespace

void begin_frame(int width_px, int height_px, Rgb background) {
  glViewport(0, 0, width_px, height_px);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width_px, height_px, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void fill_disc(double u, double v, double r, Rgb colour) { fill_ring(u, v, 0.0, r, colour); }

void fill_ring(double u, double v, double inner, double outer, Rgb colour) {
  set_colour(colour);
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k <= kDiscSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kDiscSides;
    glVertex2d(u + inner * std::cos(a), v + inner * std::sin(a));
    glVertex2d(u + outer * std::cos(a), v + outer * std::sin(a));
  }
  glEnd();
}

void fill_rect(double l, double t, double r, double b, Rgb colour) {
  set_colour(colour);
  glRectd(l, t, r, b);
}

void fill_bar(std::array<double, 2> a, std::array<double, 2> b, double width, Rgb colour) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return;
  const double nx = -dy / len * width / 2, ny = dx / len * width / 2;
  set_colour(colour);
  glBegin(GL_QUADS);
  glVertex2d(a[0] + nx, a[1] + ny);
  glVertex2d(b[0] + nx, b[1] + ny);
  glVertex2d(b[0] - nx, b[1] - ny);
  glVertex2d(a[0] - nx, a[1] - ny);
  glEnd();
}

void draw_grey_image(const GreyImage& image) {
  static GLuint texture = 0;
  if (texture == 0) glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, image.width, image.height, 0, GL_LUMINANCE,
               GL_UNSIGNED_BYTE, image.pixels.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  // Texture row 0 is the image's top row, drawn at v = 0: nearest sampling at pixel centres.
  glBegin(GL_QUADS);
  glTexCoord2d(0, 0);
  glVertex2d(0, 0);
  glTexCoord2d(1, 0);
  glVertex2d(image.width, 0);
  glTexCoord2d(1, 1);
  glVertex2d(image.width, image.height);
  glTexCoord2d(0, 1);
  glVertex2d(0, image.height);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

double text_width_px(const char* text, double dot_px) {
  const auto n = static_cast<double>(std::strlen(text));
  return n > 0 ? (n * 6 - 1) * dot_px : 0.0;
}

double draw_text(const char* text, double u, double v, double dot_px, Rgb colour) {
  set_colour(colour);
  double x = u;
  for (const char* p = text; *p; ++p, x += 6 * dot_px) {
    const Glyph* g = find_glyph(*p);
    if (!g) continue;
    for (int row = 0; row < 7; ++row) {
      for (int col = 0; col < 5; ++col) {
        if (g->rows[row] & (0x10 >> col)) {
          glRectd(x + col * dot_px, v + row * dot_px, x + (col + 1) * dot_px,
                  v + (row + 1) * dot_px);
        }
      }
    }
  }
  return text_width_px(text, dot_px);
}

}  // namespace chaserig::stimulus
