// `chaserig report`: a session's or a dataset's figures and tables into DIR/index.html, with
// every figure as SVG and PDF beside it; written atomically (a failure leaves nothing behind).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/progress.hpp"
#include "experiments/report_figures.hpp"

namespace chaserig::experiments {

struct ReportOptions {
  // What Figures 3 and 4 show; default: 8 s from the first target's onset.
  std::optional<double> from_s;
  double length_s = 8.0;
  Progress* progress = nullptr;  // a dataset's sessions and subjects
  // A session's report reproduces it from its fitted model (seeded) and compares the two.
  bool reproduce = true;
  std::uint64_t seed = 1;
};

struct ReportResult {
  std::filesystem::path index_html;
  std::vector<std::string> figures;   // names: NAME.svg and NAME.pdf in the folder
  std::vector<std::string> warnings;  // also in the page
};

// True when `input` is a dataset (a folder that is not a session: no _motion.tsv in it or its
// motion/ folder).
bool is_dataset_folder(const std::filesystem::path& input);

// Writes the report of `input` (a SESSION or a DATASET) into `out_dir`: built in a hidden folder
// beside it and renamed into place, replacing an earlier report there. Refuses (OutputError) an
// existing `out_dir` that is not a report; InputError for input it cannot report on.
ReportResult write_report(const std::filesystem::path& input, const std::filesystem::path& out_dir,
                          const ReportOptions& options = {});

}  // namespace chaserig::experiments
