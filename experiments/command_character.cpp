// `chaserig character`: the generative model drives a drawn arm whose fingertip chases the target
// the user moves with the mouse, or a session's targets, in real time, so a fitted subject can be
// watched chasing; or the arm replays a session's path (a recording, or one chaserig generate
// reproduced). The arm is posed by the BVH export's IK.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "acquisition/clock.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "calibration/display_geometry.hpp"
#include "experiments/commands.hpp"
#include "experiments/presenter_choice.hpp"
#include "experiments/session_input.hpp"
#include "fitting/model_params.hpp"
#include "stimulus/character_scene.hpp"
#include "stimulus/gl_window.hpp"
#include "stimulus/window_display.hpp"

namespace chaserig::experiments {

void add_character_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "character",
      "Watch the chasing model's arm chase a target you move with the mouse (or a session's "
      "targets), or replay a session's path");
  auto model = std::make_shared<std::string>();
  auto display = std::make_shared<std::string>();
  auto window_choice = std::make_shared<WindowChoice>();
  auto seed = std::make_shared<std::uint64_t>(1);
  auto duration = std::make_shared<double>(0.0);
  auto targets = std::make_shared<std::string>();
  auto replay = std::make_shared<std::string>();
  auto shoulder_mm = std::make_shared<std::vector<double>>();
  auto arm_mm = std::make_shared<std::array<double, 3>>(
      std::array<double, 3>{1e3 * fitting::ArmLengths{}.upper_m, 1e3 * fitting::ArmLengths{}.fore_m,
                            1e3 * fitting::ArmLengths{}.hand_m});
  cmd->add_option("--model", *model, "Model JSON (default: the paper's fitted values)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--display", *display,
                  "Display geometry JSON (default: the size the monitor reports)")
      ->check(CLI::ExistingFile);
  add_window_options(cmd, *window_choice);
  cmd->add_option("--seed", *seed, "Seed of the model's jitter")->capture_default_str();
  cmd->add_option("--duration", *duration, "End after this many seconds (default: at Esc)")
      ->check(CLI::Range(0.0, 24 * 3600.0));
  auto* targets_opt = cmd->add_option(
      "--targets", *targets,
      "SESSION (a _motion.tsv or its folder): the model chases its targets, at their times");
  auto* replay_opt = cmd->add_option(
      "--replay", *replay,
      "SESSION: the arm replays its fingertip path (e.g. a chaserig generate reproduction) "
      "with its targets");
  targets_opt->excludes(replay_opt);
  cmd->add_option("--shoulder-mm", *shoulder_mm,
                  "Shoulder X,Y,Z in the screen frame, mm (default: as chaserig export's BVH)")
      ->expected(3)
      ->delimiter(',');
  cmd->add_option("--upper-arm-mm", (*arm_mm)[0], "Shoulder to elbow, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--forearm-mm", (*arm_mm)[1], "Elbow to wrist, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--hand-mm", (*arm_mm)[2], "Wrist to index fingertip, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->callback([=] {
    stimulus::CharacterOptions options;
    options.arm = {1e-3 * (*arm_mm)[0], 1e-3 * (*arm_mm)[1], 1e-3 * (*arm_mm)[2]};
    if (!shoulder_mm->empty()) {
      options.shoulder_m =
          Vec3{1e-3 * (*shoulder_mm)[0], 1e-3 * (*shoulder_mm)[1], 1e-3 * (*shoulder_mm)[2]};
    }
    const std::string session = targets->empty() ? *replay : *targets;
    if (!session.empty()) {
      const auto motion = resolve_motion_tsv(session);
      for (const auto& e : acquisition::read_events(required_events_tsv(motion))) {
        options.schedule.push_back({e.onset_s, {e.x_m, e.y_m}});
      }
      if (!replay->empty()) {
        auto rec = acquisition::read_motion(motion);
        stimulus::CharacterPath path;
        path.t_s = std::move(rec.latency_s);
        path.valid = std::move(rec.valid);
        path.position_m = std::move(rec.finger_m);
        options.path = std::move(path);
      }
    }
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
    const bool replaying = !options.schedule.empty();
    stimulus::CharacterScene scene(window, d, params, *seed, clock, std::move(options));
    std::cout << (replaying
                      ? "character: replaying " + session + "; Esc ends\n"
                      : std::string("character: move the mouse to move the target; Esc ends\n"));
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
