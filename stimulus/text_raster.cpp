// Layout in the font's unhinted advances (so a line's width does not depend on the grid), glyphs
// rasterised with light hinting (vertical only: crisp stems, shapes kept) at rounded pen
// positions, lines centred on their advance width, the block cropped to its ink.
#include "stimulus/text_raster.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace chaserig::stimulus {

namespace {

constexpr char32_t kReplacement = 0xFFFD;

// UTF-8 to code points; a malformed sequence becomes U+FFFD, so any text shows something.
std::u32string decode_utf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b < 0x80             ? 0
                      : (b & 0xE0) == 0xC0 ? 1
                      : (b & 0xF0) == 0xE0 ? 2
                      : (b & 0xF8) == 0xF0 ? 3
                                           : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto n = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = ok && (n & 0xC0) == 0x80;
      c = (c << 6) | (n & 0x3F);
    }
    out.push_back(ok ? c : kReplacement);
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

std::vector<std::u32string> split(const std::u32string& s, char32_t at) {
  std::vector<std::u32string> parts(1);
  for (char32_t c : s) {
    if (c == at) {
      parts.emplace_back();
    } else {
      parts.back().push_back(c);
    }
  }
  return parts;
}

GreyImage crop_to_ink(const GreyImage& im) {
  int left = im.width, right = -1, top = im.height, bottom = -1;
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      if (im.at(u, v) == 0) continue;
      left = std::min(left, u);
      right = std::max(right, u);
      top = std::min(top, v);
      bottom = std::max(bottom, v);
    }
  }
  if (right < 0) return {};
  GreyImage out(right - left + 1, bottom - top + 1, 0);
  for (int v = top; v <= bottom; ++v) {
    for (int u = left; u <= right; ++u) out.at(u - left, v - top) = im.at(u, v);
  }
  return out;
}

}  // namespace

Font::Font(const std::string& path) : path_(path) {
  if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("FreeType failed to start");
  if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0 || !FT_IS_SCALABLE(face_)) {
    if (face_) FT_Done_Face(face_);
    FT_Done_FreeType(library_);
    throw std::runtime_error(path + ": not a scalable font FreeType can read");
  }
  cap_units_ = 0.7 * face_->units_per_EM;  // typical, for a font without an H
  if (FT_Load_Char(face_, 'H', FT_LOAD_NO_SCALE) == 0 && face_->glyph->metrics.height > 0) {
    cap_units_ = static_cast<double>(face_->glyph->metrics.height);
  }
}

Font::~Font() {
  FT_Done_Face(face_);
  FT_Done_FreeType(library_);
}

double Font::advance_px(char32_t c) const {
  if (FT_Load_Char(face_, c, FT_LOAD_TARGET_LIGHT) != 0) return 0.0;
  return static_cast<double>(face_->glyph->linearHoriAdvance) / 65536.0;
}

GreyImage Font::render(const std::string& text, const TextBlockStyle& style) const {
  const std::u32string codes = decode_utf8(text);
  TextBlockStyle s = style;
  GreyImage im = render_at(codes, s);
  // A word wider than the block, or more lines than fit: smaller, a few times at most.
  for (int k = 0; k < 8 && (im.width > s.max_width_px || im.height > s.max_height_px); ++k) {
    s.cap_height_px *= 0.97 * std::min(s.max_width_px / im.width, s.max_height_px / im.height);
    im = render_at(codes, s);
  }
  return im;
}

GreyImage Font::render_at(const std::u32string& text, const TextBlockStyle& s) const {
  const double em_px = s.cap_height_px * face_->units_per_EM / cap_units_;
  FT_Set_Char_Size(face_, 0, std::lround(em_px * 64), 72, 72);  // 72 dpi: points are pixels
  auto width_of = [&](const std::u32string& run) {
    double w = 0.0;
    for (char32_t c : run) w += advance_px(c);
    return w;
  };
  const double space = advance_px(U' ');
  std::vector<std::u32string> lines;
  std::vector<double> widths;
  for (const std::u32string& paragraph : split(text, U'\n')) {
    std::u32string line;
    double line_w = 0.0;
    for (const std::u32string& word : split(paragraph, U' ')) {
      if (word.empty()) continue;
      const double word_w = width_of(word);
      if (!line.empty() && line_w + space + word_w > s.max_width_px) {
        lines.push_back(line);
        widths.push_back(line_w);
        line.clear();
      }
      if (!line.empty()) {
        line += U' ';
        line_w += space;
      } else {
        line_w = 0.0;
      }
      line += word;
      line_w += word_w;
    }
    lines.push_back(line);  // an empty one is a blank line between paragraphs
    widths.push_back(line.empty() ? 0.0 : line_w);
  }
  const double widest = *std::max_element(widths.begin(), widths.end());
  const double line_px = s.line_spacing * s.cap_height_px;
  const int pad = static_cast<int>(std::ceil(em_px));  // room for bearings, ascent and descent
  GreyImage canvas(static_cast<int>(std::ceil(widest)) + 2 * pad,
                   static_cast<int>(std::ceil(s.cap_height_px +
                                              static_cast<double>(lines.size() - 1) * line_px)) +
                       2 * pad,
                   0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const long baseline = std::lround(pad + s.cap_height_px + static_cast<double>(i) * line_px);
    double pen = pad + (widest - widths[i]) / 2;
    for (char32_t c : lines[i]) {
      if (FT_Load_Char(face_, c, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) continue;
      const FT_GlyphSlot g = face_->glyph;
      const FT_Bitmap& b = g->bitmap;
      const long left = std::lround(pen) + g->bitmap_left;
      const long top = baseline - g->bitmap_top;
      for (unsigned row = 0; row < b.rows; ++row) {
        for (unsigned col = 0; col < b.width; ++col) {
          const long u = left + static_cast<long>(col), v = top + static_cast<long>(row);
          if (u < 0 || v < 0 || u >= canvas.width || v >= canvas.height) continue;
          std::uint8_t& p = canvas.at(static_cast<int>(u), static_cast<int>(v));
          p = std::max(p, b.buffer[static_cast<long>(row) * b.pitch + col]);
        }
      }
      pen += static_cast<double>(g->linearHoriAdvance) / 65536.0;
    }
  }
  return crop_to_ink(canvas);
}

}  // namespace chaserig::stimulus
