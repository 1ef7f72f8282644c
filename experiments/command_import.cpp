// `chaserig import csv`: turn a recording from elsewhere into a ChaseRig session.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/dataset/csv_import.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_import_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Import a recording from elsewhere as a session");
  cmd->require_subcommand(1);
  auto* csv = cmd->add_subcommand("csv", "Import a delimited text file (CSV, TSV, blanks)");
  struct Args {
    std::string file, time_unit = "s", pos_unit = "m", out, subject, session;
    int time_col = 0, skip = -1;
    std::vector<int> pos_cols;
  };
  auto a = std::make_shared<Args>();
  csv->add_option("FILE", a->file, "The recording")->required()->check(CLI::ExistingFile);
  csv->add_option("--time-col", a->time_col, "Time column, counted from 1")
      ->required()
      ->check(CLI::Range(1, 10000));
  csv->add_option("--time-unit", a->time_unit, "s or ms")->check(CLI::IsMember({"s", "ms"}));
  csv->add_option("--pos-cols", a->pos_cols, "Position columns x,y[,z], counted from 1")
      ->required()
      ->delimiter(',')
      ->expected(2, 3)
      ->check(CLI::Range(1, 10000));
  csv->add_option("--pos-unit", a->pos_unit, "m, cm or mm")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  csv->add_option("--skip", a->skip, "Header rows to skip (default: detected)")
      ->check(CLI::Range(0, 1000000));
  csv->add_option("--out", a->out, "Dataset folder")->required();
  csv->add_option("--subject", a->subject, "Subject label")->required();
  csv->add_option("--session", a->session, "Session label")->required();
  csv->callback([a] {
    acquisition::CsvImportOptions o;
    o.time_col = a->time_col;
    o.time_scale = a->time_unit == "ms" ? 1e-3 : 1.0;
    o.pos_cols = a->pos_cols;
    o.pos_scale = a->pos_unit == "mm" ? 1e-3 : a->pos_unit == "cm" ? 1e-2 : 1.0;
    o.skip_rows = a->skip;
    const acquisition::SessionPaths out{a->out, a->subject, a->session, "imported"};
    const auto r = acquisition::import_csv(a->file, o, out);
    for (const auto& w : r.warnings) std::cerr << "chaserig: warning: " << w << "\n";
    std::cout << "motion    " << r.paths.motion_tsv().string() << "\n"
              << "imported  " << r.rows << " rows over " << r.duration_s << " s ("
              << r.median_rate_hz << " Hz median), " << r.invalid << " invalid\n";
  });
}

}  // namespace chaserig::experiments
