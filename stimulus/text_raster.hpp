// Text for the subject's screens: a FreeType face that sets UTF-8 text as a block of centred,
// word-wrapped lines at a given cap height, rendered once to an anti-aliased coverage image.
#pragma once

#include <string>

#include "stimulus/image.hpp"

struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace chaserig::stimulus {

struct TextBlockStyle {
  double cap_height_px = 40.0;  // the height of a capital H
  double max_width_px = 1000.0;
  double max_height_px = 1000.0;
  double line_spacing = 1.7;  // baseline to baseline, in cap heights
};

class Font {
 public:
  // Throws std::runtime_error naming the file when FreeType cannot open it as a font.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  const std::string& path() const { return path_; }
  // Lines break at '\n' and between words, to fit max_width_px; each line is centred. A block
  // that would not fit max_width_px x max_height_px is set smaller until it does. The image is
  // cropped to the ink (0: background, 255: covered); empty for text without ink.
  GreyImage render(const std::string& text, const TextBlockStyle& style) const;

 private:
  GreyImage render_at(const std::u32string& text, const TextBlockStyle& style) const;
  double advance_px(char32_t c) const;  // at the size set last

  std::string path_;
  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;
  double cap_units_ = 0.0;  // the H's height in font units
};

}  // namespace chaserig::stimulus
