// Presenter options and the window they open.
#include "experiments/presenter_choice.hpp"

#include "stimulus/window_display.hpp"

namespace chaserig::experiments {

PresenterChoice PresenterOptions::choice() const {
  return presenter == "window"     ? PresenterChoice::Window
         : presenter == "headless" ? PresenterChoice::Headless
                                   : PresenterChoice::Auto;
}

std::optional<int> PresenterOptions::monitor_index() const {
  return monitor >= 0 ? std::optional<int>(monitor) : std::nullopt;
}

void add_presenter_options(CLI::App* cmd, PresenterOptions& options) {
  cmd->add_option("--presenter", options.presenter,
                  "window, headless, or auto: the window when a display is present")
      ->check(CLI::IsMember({"auto", "window", "headless"}))
      ->capture_default_str();
  cmd->add_option("--monitor", options.monitor,
                  "Fullscreen on this monitor (0 = primary); default windowed")
      ->check(CLI::Range(0, 63));
}

std::unique_ptr<stimulus::GlWindow> open_window(
    PresenterChoice choice, std::optional<int> monitor,
    const std::optional<calibration::DisplayGeometry>& file) {
  if (choice == PresenterChoice::Headless) return nullptr;
  try {
    return std::make_unique<stimulus::GlWindow>(stimulus::window_options_for(monitor, file));
  } catch (const stimulus::DisplayUnavailable&) {
    if (choice == PresenterChoice::Window || monitor) throw;
    return nullptr;
  }
}

}  // namespace chaserig::experiments
