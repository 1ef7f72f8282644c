// The subject's text on the stimulus window: messages set at a physical cap height (legible at
// the same distance on any monitor), centred, each rendered once and kept as a texture.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "calibration/display_geometry.hpp"
#include "stimulus/gl_draw.hpp"
#include "stimulus/text_raster.hpp"

namespace chaserig::stimulus {

class ScreenText {
 public:
  // Throws std::runtime_error when the font cannot be found or read.
  ScreenText(const calibration::DisplayGeometry& display, double cap_height_mm,
             const std::string& font_file);

  // `text` at `scale` times the cap height, its ink centred on the display.
  void draw_centred(const std::string& text, Rgb colour, double scale = 1.0);
  // Centred left to right, one cap height below the top edge (a banner over the scene).
  void draw_top(const std::string& text, Rgb colour);
  // Renders now, so the frame that first shows the text does no rasterising.
  void prepare(const std::string& text, double scale = 1.0) { texture(text, scale); }

  double cap_height_px() const { return cap_px_; }
  const std::string& font_file() const { return font_.path(); }

 private:
  const CoverageTexture& texture(const std::string& text, double scale);

  struct Cached {
    std::string text;
    double scale = 1.0;
    std::unique_ptr<CoverageTexture> texture;
  };
  Font font_;
  int width_px_ = 0, height_px_ = 0;
  double cap_px_ = 0.0;
  std::vector<Cached> cache_;  // least recently used first
};

}  // namespace chaserig::stimulus
