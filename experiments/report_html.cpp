// Writing the report page: escaping, base64 for the data: URIs, the fixed-size blocks.
#include "experiments/report_html.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>

#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

std::string html_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string render_html(const HtmlPage& page, const std::filesystem::path& dir) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << html_escaped(page.title) << "</title>\n<style>\n"
    << "body { margin: 0; font-family: 'DejaVu Sans', sans-serif; color: #222; background: #fff; "
       "}\n"
    << ".page { padding: 0 " << kPagePaddingPx << "px; }\n"
    << "header { height: " << kHeaderPx << "px; overflow: hidden; box-sizing: border-box; "
    << "padding-top: 12px; }\n"
    << "header h1 { font-size: 24px; margin: 0 0 8px 0; }\n"
    << "header p { margin: 2px 0; font-size: 14px; }\n"
    << ".figure { height: " << kFigureBlockPx << "px; overflow: hidden; position: relative; }\n"
    << ".figure h2 { font-size: 18px; line-height: " << kCaptionTopPx - 8
    << "px; height: " << kCaptionTopPx << "px; margin: 0; }\n"
    << ".figure img { display: block; width: " << kImageWidthPx << "px; height: " << kImageHeightPx
    << "px; object-fit: contain; object-position: left top; }\n"
    << ".figure p { font-size: 14px; margin: 6px 0; max-width: " << kImageWidthPx << "px; }\n"
    << "table { border-collapse: collapse; margin: 8px 0 24px 0; font-size: 14px; }\n"
    << "th, td { border: 1px solid #bbb; padding: 3px 8px; text-align: right; }\n"
    << "th { background: #eee; }\ntd:first-child, th:first-child { text-align: left; }\n"
    << ".warnings { color: #8a4b00; font-size: 14px; }\n"
    << "</style>\n</head>\n<body>\n<div class=\"page\">\n<header>\n<h1>" << html_escaped(page.title)
    << "</h1>\n";
  for (const auto& f : page.facts) h << "<p>" << html_escaped(f) << "</p>\n";
  h << "</header>\n";
  for (const auto& f : page.figures) {
    const std::string svg = read_text_file(dir / (f.name + ".svg"));
    h << "<section class=\"figure\" id=\"fig-" << f.name << "\">\n<h2>" << html_escaped(f.title)
      << "</h2>\n<img alt=\"" << html_escaped(f.title) << "\" src=\"data:image/svg+xml;base64,"
      << base64(svg) << "\">\n<p>" << html_escaped(f.caption) << " Files: <a href=\"" << f.name
      << ".svg\">" << f.name << ".svg</a>, <a href=\"" << f.name << ".pdf\">" << f.name
      << ".pdf</a>.</p>\n</section>\n";
  }
  for (const auto& t : page.tables) {
    h << "<section>\n<h2>" << html_escaped(t.title) << "</h2>\n<table>\n<tr>";
    for (const auto& c : t.header) h << "<th>" << html_escaped(c) << "</th>";
    h << "</tr>\n";
    for (const auto& r : t.rows) {
      h << "<tr>";
      for (const auto& c : r) h << "<td>" << html_escaped(c) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n</section>\n";
  }
  if (!page.warnings.empty()) {
    h << "<section class=\"warnings\">\n<h2>Warnings</h2>\n<ul>\n";
    for (const auto& w : page.warnings) h << "<li>" << html_escaped(w) << "</li>\n";
    h << "</ul>\n</section>\n";
  }
  h << "</div>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace chaserig::experiments
