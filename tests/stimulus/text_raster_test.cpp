// FreeType text for the subject's screens, without a window: the cap height is the one asked
// for, lines wrap and centre, edges are anti-aliased, any UTF-8 shows, a bad font is named.
#include "stimulus/text_raster.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "stimulus/font_file.hpp"

namespace chaserig::stimulus {
namespace {

// The coverage down one column, in pixels: a stem's exact height, edges included.
double column_height(const GreyImage& im, int u) {
  double sum = 0;
  for (int v = 0; v < im.height; ++v) sum += im.at(u, v) / 255.0;
  return sum;
}

// Rows that have ink, top to bottom, as [first, last] runs: one run per line of text.
std::vector<std::array<int, 2>> ink_rows(const GreyImage& im) {
  std::vector<std::array<int, 2>> runs;
  for (int v = 0; v < im.height; ++v) {
    bool ink = false;
    for (int u = 0; u < im.width && !ink; ++u) ink = im.at(u, v) > 0;
    if (!ink) continue;
    if (!runs.empty() && runs.back()[1] == v - 1) {
      runs.back()[1] = v;
    } else {
      runs.push_back({v, v});
    }
  }
  return runs;
}

// Left and right ink columns of rows [top, bottom].
std::array<int, 2> ink_columns(const GreyImage& im, int top, int bottom) {
  int left = im.width, right = -1;
  for (int v = top; v <= bottom; ++v) {
    for (int u = 0; u < im.width; ++u) {
      if (im.at(u, v) == 0) continue;
      left = std::min(left, u);
      right = std::max(right, u);
    }
  }
  return {left, right};
}

TEST(TextRaster, CapitalsAreTheRequestedHeight) {
  const Font font(find_font_file());
  for (double cap : {12.0, 23.5, 37.8, 80.0}) {
    TextBlockStyle s;
    s.cap_height_px = cap;
    const GreyImage im = font.render("H", s);
    EXPECT_NEAR(im.height, cap, 1.0) << cap;
    // The stem, anti-aliased edges and all, is the cap height within light hinting's snap to
    // the pixel grid.
    EXPECT_NEAR(column_height(im, 1 + static_cast<int>(cap / 20)), cap, 1.0) << cap;
  }
}

TEST(TextRaster, EdgesAreAntiAliasedNotBlocks) {
  const Font font(find_font_file());
  TextBlockStyle s;
  s.cap_height_px = 30;
  const GreyImage im = font.render("Chase the circle", s);
  std::size_t ink = 0, partial = 0;
  std::set<int> levels;
  for (std::uint8_t p : im.pixels) {
    if (p == 0) continue;
    ++ink;
    if (p < 255) ++partial;
    levels.insert(p);
  }
  EXPECT_GT(partial, ink / 5) << "curves and diagonals have partly covered pixels";
  EXPECT_GT(levels.size(), 64u);
}

TEST(TextRaster, LinesWrapToTheWidthAndAreCentred) {
  const Font font(find_font_file());
  TextBlockStyle s;
  s.cap_height_px = 20;
  s.max_width_px = 300;
  const GreyImage im = font.render("one two three four five six seven eight nine ten", s);
  EXPECT_LE(im.width, 300);
  const auto lines = ink_rows(im);
  ASSERT_GE(lines.size(), 2u);
  for (const auto& line : lines) {
    const auto cols = ink_columns(im, line[0], line[1]);
    // Each line's ink is centred on the block within a couple of pixels (side bearings).
    EXPECT_NEAR((cols[0] + cols[1] + 1) / 2.0, im.width / 2.0, 2.5);
  }
  // Baselines 1.7 cap heights apart: the tops of successive lines (x-height or cap) are too.
  const auto first_x = lines[0][0], second_x = lines[1][0];
  EXPECT_NEAR(second_x - first_x, 1.7 * 20, 8.0);
}

TEST(TextRaster, NewlinesBreakAndABlankLineSeparatesParagraphs) {
  const Font font(find_font_file());
  TextBlockStyle s;
  s.cap_height_px = 20;
  const auto one = ink_rows(font.render("HI\nHI", s));
  const auto gap = ink_rows(font.render("HI\n\nHI", s));
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(gap.size(), 2u);
  EXPECT_NEAR(one[1][0] - one[0][0], 34, 1.0);
  EXPECT_NEAR(gap[1][0] - gap[0][0], 68, 1.0);
}

TEST(TextRaster, TextTooBigForTheBlockIsSetSmallerUntilItFits) {
  const Font font(find_font_file());
  TextBlockStyle s;
  s.cap_height_px = 100;
  s.max_width_px = 400;
  s.max_height_px = 150;
  const GreyImage im = font.render("Incomprehensibilities and more words than fit", s);
  EXPECT_LE(im.width, 400);
  EXPECT_LE(im.height, 150);
  EXPECT_GT(im.width, 200) << "shrunk only as far as it must";
}

TEST(TextRaster, AnyUtf8ShowsAndMalformedBytesDoNotBreakIt) {
  const Font font(find_font_file());
  TextBlockStyle s;
  s.cap_height_px = 20;
  const GreyImage umlaut = font.render("\xC3\x9C", s);  // U+00DC, Ü: taller than a U
  EXPECT_GT(umlaut.height, 22);
  const GreyImage bad = font.render("a\xFF\xC3", s);
  EXPECT_GT(bad.width, 0);
  EXPECT_EQ(font.render(" \n ", s).width, 0) << "no ink, no image";
}

TEST(TextRaster, AFileThatIsNotAFontIsNamed) {
  try {
    Font font(CHASERIG_BINARY_DIR "/CMakeCache.txt");
    ADD_FAILURE() << "a text file is not a font";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CMakeCache.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chaserig::stimulus
