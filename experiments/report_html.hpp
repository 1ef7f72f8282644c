// The report's index.html: self-contained (each figure's SVG embedded as a data: URI, so it opens
// offline and on its own), figures at fixed places, tables after them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace chaserig::experiments {

// The page's fixed layout, which the screenshot test relies on: a header of kHeaderPx, then one
// block of kFigureBlockPx per figure, its image drawn in a kImageWidthPx x kImageHeightPx box
// (kept in proportion, top left) kCaptionTopPx below the block's top and kPagePaddingPx from the
// left; the tables follow the last figure.
inline constexpr int kPagePaddingPx = 20;
inline constexpr int kHeaderPx = 160;
inline constexpr int kFigureBlockPx = 680;
inline constexpr int kCaptionTopPx = 40;
inline constexpr int kImageWidthPx = 840;
inline constexpr int kImageHeightPx = 560;

struct HtmlFigure {
  std::string name;     // NAME.svg and NAME.pdf beside index.html
  std::string title;    // the block's heading
  std::string caption;  // what it shows (plain text)
};

struct HtmlTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // plain text cells
};

struct HtmlPage {
  std::string title;
  std::vector<std::string> facts;  // header lines (plain text)
  std::vector<HtmlFigure> figures;
  std::vector<HtmlTable> tables;
  std::vector<std::string> warnings;
};

std::string html_escaped(const std::string& text);
std::string base64(const std::string& bytes);
// The page, with each figure's DIR/NAME.svg read and embedded.
std::string render_html(const HtmlPage& page, const std::filesystem::path& dir);

}  // namespace chaserig::experiments
