// Window or headless, fullscreen or windowed: the --presenter, --monitor and --windowed options
// shared by the commands that show something, and opening the stimulus window they choose.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "calibration/display_geometry.hpp"
#include "stimulus/gl_window.hpp"

// Declared, not included: this header reaches the session and study code, which need no parser.
namespace CLI {
class App;
}  // namespace CLI

namespace chaserig::experiments {

// Auto: the window when a display is present (DISPLAY set and GLFW initialises), else headless.
enum class PresenterChoice { Auto, Window, Headless };

// Fullscreen on a monitor (the primary by default), or a window when asked for.
struct WindowChoice {
  int monitor = 0;
  bool windowed = false;
  bool given = false;  // --monitor or --windowed was given: a window is wanted

  std::optional<int> monitor_index() const;  // nullopt: windowed
};

// --monitor N and --windowed (they exclude each other).
void add_window_options(CLI::App* cmd, WindowChoice& choice);

struct PresenterOptions {
  std::string presenter = "auto";
  WindowChoice window;

  // Auto with --monitor or --windowed given is the window: no display is then an error.
  PresenterChoice choice() const;
  std::optional<int> monitor_index() const { return window.monitor_index(); }
};

// --presenter and the window options.
void add_presenter_options(CLI::App* cmd, PresenterOptions& options);

// The window, or nullptr when Auto finds no display. Throws for a monitor or display file that
// does not work, and (Window) for no display.
std::unique_ptr<stimulus::GlWindow> open_window(
    PresenterChoice choice, std::optional<int> monitor,
    const std::optional<calibration::DisplayGeometry>& file);

}  // namespace chaserig::experiments
