// `chaserig board`: writes a printable AprilTag grid PNG for camera calibration and its
// description (the pattern layout format, in board metres) beside it as BOARD.json.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "calibration/layout_json.hpp"
#include "calibration/pattern_layout.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {
namespace {

struct BoardOptions {
  int rows = 0;
  int cols = 0;
  double tag_mm = 0.0;
  double gap_mm = -1.0;  // -1: a quarter of the tag
  double dpi = 300.0;
  std::string family = "tag36h11";
  int first_id = 0;
  std::string out;
};

void run_board(const BoardOptions& o) {
  using namespace calibration;
  const TagFamily family(o.family);
  // Whole pixels per module keep the print crisp; the board's metric size follows from tag_mm.
  const int module_px =
      std::max(1, static_cast<int>(std::lround(o.tag_mm / family.border_modules() * o.dpi / 25.4)));
  const int tag_px = module_px * family.border_modules();
  const double gap_mm = o.gap_mm < 0 ? o.tag_mm / 4 : o.gap_mm;
  const double px_per_mm = tag_px / o.tag_mm;
  const int gap_px = static_cast<int>(std::lround(gap_mm * px_per_mm));
  const int margin_px = std::max(gap_px, module_px * family.total_modules() / 2);
  DisplayGeometry sheet;
  sheet.width_px = 2 * margin_px + o.cols * tag_px + (o.cols - 1) * gap_px;
  sheet.height_px = 2 * margin_px + o.rows * tag_px + (o.rows - 1) * gap_px;
  sheet.width_m = sheet.width_px / px_per_mm * 1e-3;
  sheet.height_m = sheet.height_px / px_per_mm * 1e-3;
  GridSpec grid;
  grid.rows = o.rows;
  grid.cols = o.cols;
  grid.tag_px = tag_px;
  grid.gap_px = gap_px;
  grid.left = margin_px;
  grid.top = margin_px;
  grid.first_id = o.first_id;
  PatternLayout layout;
  try {
    layout = layout_grid(sheet, family, grid);
  } catch (const std::invalid_argument& e) {
    throw CommandFailed(std::string("board: ") + e.what(), kExitUsage);
  }

  const std::string json_path = std::filesystem::path(o.out).replace_extension(".json").string();
  bool written = false;
  try {
    written = cv::imwrite(o.out, render_layout(layout));
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw CommandFailed(o.out + ": cannot write the board image", kExitOutput);
  try {
    write_layout(json_path, layout);
  } catch (const std::runtime_error& e) {
    throw CommandFailed(e.what(), kExitOutput);
  }
  std::cout << "board: " << o.rows << " x " << o.cols << " " << o.family << " tags (ids "
            << o.first_id << "-" << o.first_id + o.rows * o.cols - 1 << "), " << o.tag_mm
            << " mm, sheet " << sheet.width_m * 1e3 << " x " << sheet.height_m * 1e3 << " mm\n"
            << "print at " << px_per_mm * 25.4 << " dpi (no scaling) so tags are " << o.tag_mm
            << " mm; measure one and fix tag size in " << json_path << " if not\n"
            << "wrote " << o.out << " and " << json_path << "\n";
}

}  // namespace

void add_board_command(CLI::App& app) {
  auto o = std::make_shared<BoardOptions>();
  auto* cmd = app.add_subcommand("board", "Write a printable AprilTag grid for camera calibration");
  cmd->add_option("--rows", o->rows, "Tag rows")->required()->check(CLI::Range(1, 100));
  cmd->add_option("--cols", o->cols, "Tag columns")->required()->check(CLI::Range(1, 100));
  cmd->add_option("--tag-mm", o->tag_mm, "Tag size (black border edge), mm")
      ->required()
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--gap-mm", o->gap_mm, "Gap between tags, mm (default: tag/4)")
      ->check(CLI::Range(0.1, 2000.0));
  cmd->add_option("--dpi", o->dpi, "Printer resolution")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--family", o->family, "AprilTag family")->capture_default_str();
  cmd->add_option("--first-id", o->first_id, "Id of the top-left tag")->capture_default_str();
  cmd->add_option("--out", o->out, "Board PNG; its description goes beside it as .json")
      ->required();
  cmd->callback([o] { run_board(*o); });
}

}  // namespace chaserig::experiments
