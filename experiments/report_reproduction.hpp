// The report's recorded-against-reproduced section: the session's own fitted model run under
// its recorded schedule (chaserig generate), compared with it (chaserig compare), and the figure
// that shows the two side by side.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/gnuplot.hpp"
#include "experiments/report_figures.hpp"
#include "experiments/session_compare.hpp"

namespace chaserig::experiments {

struct Reproduction {
  std::filesystem::path model_json;  // the fitted model, as `chaserig model fit` writes it
  std::filesystem::path motion_tsv;  // the reproduced session
  std::uint64_t seed = 0;
  SessionComparison comparison;  // recorded (A) against reproduced (B)
};

// Writes DIR/model.json and the reproduced session under DIR/reproduced/ (a Motion-BIDS dataset
// of its own), at the recording's rate and fitted noise, then compares the two.
Reproduction reproduce_session(const SessionAnalysis& recorded, const fitting::ModelFit& model,
                               const std::filesystem::path& dir, std::uint64_t seed);

// Paths (top) and speeds (bottom) over the window, recorded on the left, reproduced on the right.
GnuplotFigure reproduction_figure(const SessionAnalysis& recorded,
                                  const SessionAnalysis& reproduced, const TimeWindow& w);

// The compare table's rows: feature, KS, p, n and median of each; then the path distance.
std::vector<std::vector<std::string>> comparison_rows(const SessionComparison& c);

}  // namespace chaserig::experiments
