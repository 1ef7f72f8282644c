// `chaserig board`: writes a printable AprilTag grid for camera calibration as a PNG (with its
// DPI) and a PDF of the true size, labelled, and its description (board metres) as BOARD.json.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "calibration/layout_json.hpp"
#include "calibration/pattern_layout.hpp"
#include "calibration/tag_id_ranges.hpp"
#include "experiments/commands.hpp"
#include "experiments/paper_fit.hpp"
#include "stimulus/image.hpp"
#include "stimulus/pdf_file.hpp"

namespace chaserig::experiments {
namespace {

struct BoardOptions {
  int rows = 0;
  int cols = 0;
  double tag_mm = 0.0;
  double gap_mm = -1.0;  // -1: a quarter of the tag
  double dpi = 300.0;
  std::string family = "tag36h11";
  int first_id = calibration::kBoardFirstId;  // above the on-screen pattern's ids
  std::string out;
};

// The sheet's two lines of text: what is on it and how to print it, under the grid, so a
// print found later still says what it is.
void label_sheet(cv::Mat& sheet, const std::string lines[2], int left_px, int first_baseline_px,
                 int line_px) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  int base = 0;
  const double unit_height = cv::getTextSize("Mg", font, 1.0, 1, &base).height;
  double scale = 0.6 * line_px / unit_height;
  for (int i = 0; i < 2; ++i) {
    const double width = cv::getTextSize(lines[i], font, scale, 1, &base).width;
    const double room = sheet.cols - 2 * left_px;
    if (width > room) scale *= room / width;
  }
  const int thickness = std::max(1, static_cast<int>(std::lround(scale * 1.5)));
  for (int i = 0; i < 2; ++i) {
    cv::putText(sheet, lines[i], {left_px, first_baseline_px + i * line_px}, font, scale,
                cv::Scalar(0), thickness, cv::LINE_AA);
  }
}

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
  const int line_px = std::max(1, static_cast<int>(std::lround(4.0 * px_per_mm)));  // 4 mm
  const int grid_bottom_px = margin_px + o.rows * tag_px + (o.rows - 1) * gap_px;
  DisplayGeometry sheet;
  sheet.width_px = 2 * margin_px + o.cols * tag_px + (o.cols - 1) * gap_px;
  sheet.height_px = grid_bottom_px + margin_px + 3 * line_px;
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
    check_board_ids(o.family, o.first_id, o.rows * o.cols);
  } catch (const std::invalid_argument& e) {
    throw CommandFailed(std::string("board: ") + e.what(), kExitUsage);
  }

  std::ostringstream ids, tag;
  ids << o.first_id << "-" << o.first_id + o.rows * o.cols - 1;
  tag << o.tag_mm << " mm";
  std::string lines[2] = {o.family, "print at 100 % (no scaling): one tag must measure "};
  lines[0] += "  ids ";
  lines[0] += ids.str();
  lines[0] += "  tags ";
  lines[0] += tag.str();
  lines[0] += " (black border edge)";
  lines[1] += tag.str();
  cv::Mat image = render_layout(layout);
  label_sheet(image, lines, margin_px, grid_bottom_px + margin_px + line_px, line_px);
  stimulus::GreyImage grey(image.cols, image.rows, 255);
  std::copy(image.datastart, image.dataend, grey.pixels.begin());

  const std::filesystem::path out(o.out);
  const std::string json_path = std::filesystem::path(out).replace_extension(".json").string();
  const std::string pdf_path = std::filesystem::path(out).replace_extension(".pdf").string();
  constexpr double kPointsPerMetre = 72.0 / 0.0254;
  try {
    // The exact density of the sheet, which the rounding to whole-pixel modules moves off --dpi.
    stimulus::write_grey_png(out, grey, px_per_mm * 1e3);
    stimulus::write_grey_pdf(pdf_path, grey, sheet.width_m * kPointsPerMetre,
                             sheet.height_m * kPointsPerMetre);
    write_layout(json_path, layout);
  } catch (const std::runtime_error& e) {
    throw CommandFailed(e.what(), kExitOutput);
  }
  std::cout << "board: " << o.rows << " x " << o.cols << " " << o.family << " tags (ids "
            << ids.str() << "), " << o.tag_mm << " mm, sheet " << sheet.width_m * 1e3 << " x "
            << sheet.height_m * 1e3 << " mm\n"
            << "paper: " << paper_fit(sheet.width_m * 1e3, sheet.height_m * 1e3) << "\n"
            << "print " << pdf_path << " at 100 % (no scaling, not \"fit to page\"), or " << o.out
            << " at " << px_per_mm * 25.4 << " dpi, so tags are " << o.tag_mm
            << " mm; measure one and fix tag size in " << json_path << " if not\n"
            << "wrote " << o.out << ", " << pdf_path << " and " << json_path << "\n";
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
  cmd->add_option("--first-id", o->first_id,
                  "Id of the top-left tag (tag36h11: 300 and up; 0-299 are the screen pattern's)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Board PNG; its description goes beside it as .json")
      ->required();
  cmd->callback([o] { run_board(*o); });
}

}  // namespace chaserig::experiments
