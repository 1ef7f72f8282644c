// `chaserig report (SESSION | DATASET) --out DIR`: the figures and tables of a session or a
// dataset as a self-contained index.html with each figure as SVG and PDF beside it.
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/report.hpp"

namespace chaserig::experiments {

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "Figures and tables of a session or a dataset (index.html, SVG and PDF)");
  struct Args {
    std::string input, out;
    double from_s = -1, length_s = 8.0;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SESSION|DATASET", a->input,
                  "A _motion.tsv, a session folder holding one, or a dataset folder")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", a->out, "Folder to write (replaces an earlier report there)")
      ->required();
  cmd->add_option("--from", a->from_s,
                  "Start of the stretch Figures 3 and 4 show, s (default: the first target)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--length", a->length_s, "Length of that stretch, s (default 8)")
      ->check(CLI::Range(0.5, 600.0));
  cmd->add_option("--seed", a->seed,
                  "Seed of the session reproduced from its fitted model (default 1)");
  cmd->callback([a] {
    ReportOptions o;
    if (a->from_s >= 0) o.from_s = a->from_s;
    o.length_s = a->length_s;
    o.seed = a->seed;
    auto progress = Progress::on_stderr("report", "sessions");
    o.progress = &progress;
    const auto r = write_report(a->input, a->out, o);
    for (const auto& w : r.warnings) std::cerr << "chaserig: warning: " << w << "\n";
    std::cout << "report    " << r.index_html.string() << " (" << r.figures.size()
              << " figures, each as .svg and .pdf beside it)\n";
  });
}

}  // namespace chaserig::experiments
