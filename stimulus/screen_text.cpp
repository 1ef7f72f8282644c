// Lines are kept to about 60 characters (45 cap heights) and 80 % of the width, the block to
// 90 % of the height; a few recent texts stay cached, so a changing message (a countdown) does
// not grow memory.
#include "stimulus/screen_text.hpp"

#include <algorithm>
#include <cmath>

namespace chaserig::stimulus {

namespace {

constexpr std::size_t kCachedTexts = 16;
constexpr double kLineCaps = 45.0;

}  // namespace

ScreenText::ScreenText(const calibration::DisplayGeometry& display, double cap_height_mm,
                       const std::string& font_file)
    : font_(font_file),
      width_px_(display.width_px),
      height_px_(display.height_px),
      cap_px_(cap_height_mm * 1e-3 * display.height_px / display.height_m) {}

const CoverageTexture& ScreenText::texture(const std::string& text, double scale) {
  const auto hit = std::find_if(cache_.begin(), cache_.end(), [&](const Cached& c) {
    return c.scale == scale && c.text == text;
  });
  if (hit != cache_.end()) {
    std::rotate(hit, hit + 1, cache_.end());  // now the most recent
    return *cache_.back().texture;
  }
  if (cache_.size() == kCachedTexts) cache_.erase(cache_.begin());
  TextBlockStyle style;
  style.cap_height_px = cap_px_ * scale;
  style.max_width_px = std::min(0.8 * width_px_, kLineCaps * cap_px_ * scale);
  style.max_height_px = 0.9 * height_px_;
  cache_.push_back({text, scale, std::make_unique<CoverageTexture>(font_.render(text, style))});
  return *cache_.back().texture;
}

void ScreenText::draw_centred(const std::string& text, Rgb colour, double scale) {
  const CoverageTexture& t = texture(text, scale);
  t.draw((width_px_ - t.width_px()) / 2, (height_px_ - t.height_px()) / 2, colour);
}

void ScreenText::draw_top(const std::string& text, Rgb colour) {
  const CoverageTexture& t = texture(text, 1.0);
  t.draw((width_px_ - t.width_px()) / 2, static_cast<int>(std::lround(cap_px_)), colour);
}

}  // namespace chaserig::stimulus
