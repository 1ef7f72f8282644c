// Presenter options and the window they open.
#include "experiments/presenter_choice.hpp"

#include <CLI/CLI.hpp>

#include "stimulus/window_display.hpp"

namespace chaserig::experiments {

std::optional<int> WindowChoice::monitor_index() const {
  return windowed ? std::nullopt : std::optional<int>(monitor);
}

void add_window_options(CLI::App* cmd, WindowChoice& choice) {
  auto* monitor = cmd->add_option_function<int>(
                         "--monitor",
                         [&choice](const int& n) {
                           choice.monitor = n;
                           choice.given = true;
                         },
                         "Fullscreen on this monitor (default 0, the primary)")
                      ->check(CLI::Range(0, 63));
  cmd->add_flag_function(
         "--windowed",
         [&choice](std::int64_t) {
           choice.windowed = true;
           choice.given = true;
         },
         "A window (the display file's size, else 1280x720) instead of fullscreen")
      ->excludes(monitor);
}

PresenterChoice PresenterOptions::choice() const {
  if (presenter == "headless") return PresenterChoice::Headless;
  return presenter == "window" || window.given ? PresenterChoice::Window : PresenterChoice::Auto;
}

void add_presenter_options(CLI::App* cmd, PresenterOptions& options) {
  cmd->add_option("--presenter", options.presenter,
                  "window, headless, or auto: the window when a display is present")
      ->check(CLI::IsMember({"auto", "window", "headless"}))
      ->capture_default_str();
  add_window_options(cmd, options.window);
}

std::unique_ptr<stimulus::GlWindow> open_window(
    PresenterChoice choice, std::optional<int> monitor,
    const std::optional<calibration::DisplayGeometry>& file) {
  if (choice == PresenterChoice::Headless) return nullptr;
  try {
    return std::make_unique<stimulus::GlWindow>(stimulus::window_options_for(monitor, file));
  } catch (const stimulus::DisplayUnavailable&) {
    if (choice == PresenterChoice::Window) throw;
    return nullptr;
  }
}

}  // namespace chaserig::experiments
