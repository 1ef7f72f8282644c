// Fixed-function OpenGL with an orthographic pixel projection; discs are 256-sided fans, which
// stay within a hundredth of a pixel of the true circle for any radius on a 4K display.
#include "stimulus/gl_draw.hpp"

#include <GL/gl.h>

#include <cmath>
#include <numbers>

namespace chaserig::stimulus {

namespace {

constexpr int kDiscSides = 256;

void set_colour(Rgb c) { glColor3ub(c.r, c.g, c.b); }

// A texture of 8-bit rows as they are in memory, sampled nearest, so texels land on pixels.
void upload(GLenum format, const GreyImage& image) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), image.width, image.height, 0, format,
               GL_UNSIGNED_BYTE, image.pixels.data());
}

// The bound texture 1:1 with its top-left at (u, v): texture row 0 is the image's top row.
void draw_textured_quad(double u, double v, int width, int height) {
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2d(0, 0);
  glVertex2d(u, v);
  glTexCoord2d(1, 0);
  glVertex2d(u + width, v);
  glTexCoord2d(1, 1);
  glVertex2d(u + width, v + height);
  glTexCoord2d(0, 1);
  glVertex2d(u, v + height);
  glEnd();
  glDisable(GL_TEXTURE_2D);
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
  upload(GL_LUMINANCE, image);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  draw_textured_quad(0, 0, image.width, image.height);
}

CoverageTexture::CoverageTexture(const GreyImage& coverage)
    : width_(coverage.width), height_(coverage.height) {
  if (width_ == 0 || height_ == 0) return;  // nothing to draw
  GLuint texture = 0;
  glGenTextures(1, &texture);
  texture_ = texture;
  glBindTexture(GL_TEXTURE_2D, texture_);
  upload(GL_ALPHA, coverage);
}

CoverageTexture::~CoverageTexture() {
  if (texture_ == 0) return;
  const GLuint texture = texture_;
  glDeleteTextures(1, &texture);
}

void CoverageTexture::draw(int u, int v, Rgb colour) const {
  if (texture_ == 0) return;
  glBindTexture(GL_TEXTURE_2D, texture_);
  // The colour's alpha is the texel's coverage, blended over what is drawn.
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  set_colour(colour);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  draw_textured_quad(u, v, width_, height_);
  glDisable(GL_BLEND);
}

}  // namespace chaserig::stimulus
