// `chaserig character`: the generative model drives a drawn arm whose hand chases the target the
// user moves with the mouse, in real time, so a fitted subject can be watched chasing.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "acquisition/clock.hpp"
#include "calibration/display_geometry.hpp"
#include "experiments/commands.hpp"
#include "experiments/presenter_choice.hpp"
#include "fitting/model_params.hpp"
#include "stimulus/character_scene.hpp"
#include "stimulus/gl_window.hpp"
#include "stimulus/window_display.hpp"

namespace chaserig::experiments {

void add_character_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "character", "Watch the chasing model's arm chase a target you move with the mouse");
  auto model = std::make_shared<std::string>();
  auto display = std::make_shared<std::string>();
  auto window_choice = std::make_shared<WindowChoice>();
  auto seed = std::make_shared<std::uint64_t>(1);
  auto duration = std::make_shared<double>(0.0);
  cmd->add_option("--model", *model, "Model JSON (default: the paper's fitted values)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--display", *display,
                  "Display geometry JSON (default: the size the monitor reports)")
      ->check(CLI::ExistingFile);
  add_window_options(cmd, *window_choice);
  cmd->add_option("--seed", *seed, "Seed of the model's jitter")->capture_default_str();
  cmd->add_option("--duration", *duration, "End after this many seconds (default: at Esc)")
      ->check(CLI::Range(0.0, 24 * 3600.0));
  cmd->callback([=] {
    const fitting::ModelParams params =
        model->empty() ? fitting::ModelParams{} : fitting::load_model(*model);
    std::optional<calibration::DisplayGeometry> file;
    if (!display->empty()) file = calibration::load_display(*display);
    const auto window_options = stimulus::window_options_for(window_choice->monitor_index(), file);
    std::optional<stimulus::GlWindow> window_slot;
    try {
      window_slot.emplace(window_options);
    } catch (const stimulus::DisplayUnavailable& e) {
      // The hint that comes with it names run's --presenter, which character does not have.
      throw stimulus::DisplayUnavailable(e.reason(),
                                         "; character draws in a window: run it where DISPLAY "
                                         "names an X server (e.g. under xvfb-run -a)");
    }
    stimulus::GlWindow& window = *window_slot;
    const calibration::DisplayGeometry d = stimulus::window_display(window, file, *display);
    stimulus::print_display_size(d, stimulus::window_display_size(window, file, *display),
                                 std::cerr);
    acquisition::SteadyClock clock;
    stimulus::CharacterScene scene(window, d, params, *seed, clock);
    std::cout << "character: click or drag to move the target; Esc ends\n";
    const acquisition::TimeNs end =
        *duration > 0 ? clock.now() + acquisition::ns_from_seconds(*duration) : INT64_MAX;
    long frames = 0;
    // Without vsync (Xvfb) frames are paced at 60 Hz here, as the presenter does.
    const bool pace = window.nominal_refresh_hz() <= 0;
    for (acquisition::TimeNs next = clock.now(); clock.now() < end && scene.step(); ++frames) {
      next += 16'666'667;
      if (pace) clock.sleep_until(next);
    }
    std::cout << "character: " << frames << " frames, " << scene.targets_shown()
              << " target moves\n";
  });
}

}  // namespace chaserig::experiments
