// `chaserig import csv`: turn a recording from elsewhere into a ChaseRig session.
#include <CLI/CLI.hpp>
#include <charconv>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/dataset/csv_import.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {

namespace {

// "2,3" or "2,3,4": 2 or 3 column numbers counted from 1; nullopt for anything else.
std::optional<std::vector<int>> column_list(const std::string& text) {
  std::vector<int> cols;
  std::size_t pos = 0;
  for (;;) {
    const auto comma = text.find(',', pos);
    const std::string field = text.substr(pos, comma == std::string::npos ? comma : comma - pos);
    int col = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), col);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size() || col < 1 ||
        col > 10000) {
      return std::nullopt;
    }
    cols.push_back(col);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (cols.size() < 2 || cols.size() > 3) return std::nullopt;
  return cols;
}

}  // namespace

void add_import_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Import a recording from elsewhere as a session");
  cmd->require_subcommand(1);
  auto* csv = cmd->add_subcommand("csv", "Import a delimited text file (CSV, TSV, blanks)");
  struct Args {
    std::string file, time_unit = "s", pos_unit = "m", frame = "unknown", out, subject, session;
    int time_col = 0, skip = -1;
    std::string pos_cols;
  };
  auto a = std::make_shared<Args>();
  csv->add_option("FILE", a->file, "The recording")->required()->check(CLI::ExistingFile);
  csv->add_option("--time-col", a->time_col, "Time column, counted from 1")
      ->required()
      ->check(CLI::Range(1, 10000));
  csv->add_option("--time-unit", a->time_unit, "s or ms")->check(CLI::IsMember({"s", "ms"}));
  // One string, parsed here, so that help shows its format (CLI11 would print "INT x 2").
  csv->add_option("--pos-cols", a->pos_cols, "Position columns x,y[,z], counted from 1")
      ->required()
      ->type_name("N,N[,N]")
      ->check(CLI::Validator(
          [](std::string& v) {
            return column_list(v) ? std::string()
                                  : "'" + v + "' is not 2 or 3 column numbers (1-10000) like 2,3,4";
          },
          ""));
  csv->add_option("--pos-unit", a->pos_unit, "m, cm or mm")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  csv->add_option("--frame", a->frame,
                  "Frame of the positions: screen (already in the screen frame), capture (the "
                  "tracker's own) or unknown; fit refuses capture, warns on unknown")
      ->check(CLI::IsMember({"screen", "capture", "unknown"}))
      ->capture_default_str();
  csv->add_option("--skip", a->skip, "Header rows to skip (default: detected)")
      ->check(CLI::Range(0, 1000000));
  csv->add_option("--out", a->out, "Dataset folder")->required();
  csv->add_option("--subject", a->subject, "Subject label")->required();
  csv->add_option("--session", a->session, "Session label")->required();
  csv->callback([a] {
    acquisition::CsvImportOptions o;
    o.time_col = a->time_col;
    o.time_scale = a->time_unit == "ms" ? 1e-3 : 1.0;
    o.pos_cols = *column_list(a->pos_cols);
    o.pos_scale = a->pos_unit == "mm" ? 1e-3 : a->pos_unit == "cm" ? 1e-2 : 1.0;
    o.skip_rows = a->skip;
    o.position_frame = *acquisition::position_frame_from_string(a->frame);
    const acquisition::SessionPaths out{a->out, a->subject, a->session, "imported", std::nullopt};
    const auto r = acquisition::import_csv(a->file, o, out);
    for (const auto& w : r.warnings) std::cerr << "chaserig: warning: " << w << "\n";
    std::cout << "motion    " << r.paths.motion_tsv().string() << "\n"
              << "imported  " << r.rows << " rows over " << r.duration_s << " s (" << r.rate_hz
              << " Hz), " << r.invalid << " invalid\n";
  });
}

}  // namespace chaserig::experiments
