// Figures drawn by gnuplot run as a process (its svg and pdfcairo terminals): the data go inline
// as data blocks, one script draws every figure of a report, each as NAME.svg and NAME.pdf.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace chaserig::experiments {

struct GnuplotFigure {
  std::string name;  // file stem: NAME.svg, NAME.pdf
  // Data block definitions ("$speed << EOD ... EOD"), named uniquely across the script.
  std::string data;
  // Settings and plot commands, drawn once per terminal (so multiplot figures work too).
  std::string body;
  int width_px = 840, height_px = 500;  // SVG; the PDF is the same shape, 7 inches wide
};

// "$NAME << EOD\n" + rows + "EOD\n": `rows` are lines of blank-separated numbers (a blank line
// separates blocks, which gnuplot draws as separate lines).
std::string data_block(const std::string& name, const std::string& rows);
// A text in gnuplot's double quotes, with what would end or escape it escaped.
std::string gnuplot_quoted(const std::string& text);

// Throws InputError naming the package when gnuplot is not on PATH (checked before long work).
void require_gnuplot();

// Writes DIR/figures.gp and runs gnuplot in DIR, writing every figure's NAME.svg and NAME.pdf.
// Throws InputError when gnuplot is not installed (naming the package), OutputError when it
// fails (with what it printed).
void render_figures(const std::vector<GnuplotFigure>& figures, const std::filesystem::path& dir);

}  // namespace chaserig::experiments
