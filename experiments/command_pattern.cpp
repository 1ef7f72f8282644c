// `chaserig pattern`: writes the calibration pattern exactly as the presenter shows it (a PNG
// the size of the display) and its layout JSON, for the calibration issue to detect against.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/commands.hpp"
#include "stimulus/tag_pattern.hpp"

namespace chaserig::experiments {

void add_pattern_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("pattern", "Write the AprilTag calibration pattern and its layout");
  auto out = std::make_shared<std::string>();
  auto layout = std::make_shared<std::string>();
  auto display = std::make_shared<std::string>();
  auto rows = std::make_shared<int>(0);
  auto cols = std::make_shared<int>(0);
  auto tag_mm = std::make_shared<double>(0.0);
  cmd->add_option("--out", *out, "PNG to write (display-sized, 8-bit grey)")->required();
  cmd->add_option("--layout", *layout, "Layout JSON to write (tag ids and corners)")->required();
  cmd->add_option("--display", *display, "Display geometry JSON (default: 40-inch 1920x1080)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--rows", *rows, "Rows of tags (default: fill the display)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--cols", *cols, "Columns of tags (default: fill the display)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--tag-mm", *tag_mm, "Black-border edge of each tag, mm (default: largest fit)")
      ->check(CLI::Range(0.1, 10000.0));
  cmd->callback([=] {
    const calibration::DisplayGeometry d =
        display->empty() ? calibration::DisplayGeometry{} : calibration::load_display(*display);
    stimulus::TagGridOptions o;
    if (*rows > 0) o.rows = *rows;
    if (*cols > 0) o.cols = *cols;
    if (*tag_mm > 0) o.tag_mm = *tag_mm;
    stimulus::TagPattern p;
    try {
      p = stimulus::make_tag_grid(d, o);
    } catch (const std::invalid_argument& e) {
      throw CommandFailed(e.what(), kExitUsage);
    }
    try {
      stimulus::write_grey_png(*out, p.image);
    } catch (const std::runtime_error& e) {
      throw CommandFailed(e.what(), kExitOutput);
    }
    std::ofstream f(*layout);
    f << stimulus::layout_to_json(p).dump(2) << "\n";
    if (!f) throw CommandFailed(*layout + ": cannot write the layout", kExitOutput);
    const auto& t = p.tags.front();
    std::cout << "pattern   " << *out << " (" << d.width_px << " x " << d.height_px << " px)\n"
              << "layout    " << *layout << "\n"
              << "tags      " << p.tags.size() << " tag36h11, ids " << t.id << ".."
              << p.tags.back().id << ", " << (t.corners_m[1][0] - t.corners_m[0][0]) * 1e3
              << " mm (" << t.module_px * 8 << " px) each\n";
  });
}

}  // namespace chaserig::experiments
