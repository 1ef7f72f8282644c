// Window or headless: the --presenter and --monitor options shared by the commands that show
// something, and opening the stimulus window they choose.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "calibration/display_geometry.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::experiments {

// Auto: the window when a display is present (DISPLAY set and GLFW initialises), else headless.
enum class PresenterChoice { Auto, Window, Headless };

struct PresenterOptions {
  std::string presenter = "auto";
  int monitor = -1;  // -1: windowed

  PresenterChoice choice() const;
  std::optional<int> monitor_index() const;
};

void add_presenter_options(CLI::App* cmd, PresenterOptions& options);

// The window, or nullptr when Auto finds no display. Throws for a monitor or display file that
// does not work, and (asked for explicitly) for no display.
std::unique_ptr<stimulus::GlWindow> open_window(
    PresenterChoice choice, std::optional<int> monitor,
    const std::optional<calibration::DisplayGeometry>& file);

}  // namespace chaserig::experiments
