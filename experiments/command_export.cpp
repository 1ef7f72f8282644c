// `chaserig export SESSION --format c3d|bvh|csv --out FILE`: a session for the tools of
// biomechanics (C3D), animation (BVH, an arm driven by IK) and spreadsheets (CSV).
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/dataset/recorded_stimulus.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "calibration/display_geometry.hpp"
#include "experiments/bvh_file.hpp"
#include "experiments/c3d_file.hpp"
#include "experiments/commands.hpp"
#include "experiments/csv_file.hpp"
#include "experiments/resampled_path.hpp"
#include "experiments/session_input.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace {

// The shoulder fitting::default_shoulder puts before the session's display.
Vec3 default_shoulder(const acquisition::MotionRecording& rec) {
  calibration::DisplayGeometry d;
  const auto stimulus = acquisition::recorded_stimulus_of(rec.paths);
  if (stimulus.display.is_object()) {
    d = calibration::display_from_json(stimulus.display,
                                       rec.paths.events_json().string() + ": ChaseRig.Display");
  }
  return fitting::default_shoulder(d.width_m, d.height_m);
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Export a session as C3D (biomechanics), BVH (an arm following it) or CSV");
  struct Args {
    std::string session, format, out;
    double rate = 0.0;
    std::vector<double> shoulder_mm;
    double upper_mm = 1e3 * fitting::ArmLengths{}.upper_m;
    double fore_mm = 1e3 * fitting::ArmLengths{}.fore_m;
    double hand_mm = 1e3 * fitting::ArmLengths{}.hand_m;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SESSION", a->session, "A _motion.tsv or a session folder holding one")
      ->required();
  cmd->add_option("--format", a->format, "c3d, bvh or csv")
      ->required()
      ->check(CLI::IsMember({"c3d", "bvh", "csv"}));
  cmd->add_option("--out", a->out, "File to write")->required();
  auto* rate = cmd->add_option("--rate", a->rate,
                               "C3D/BVH frame rate, Hz (default: the session's nominal rate)")
                   ->check(CLI::Range(0.001, 100000.0));
  cmd->add_option("--shoulder-mm", a->shoulder_mm,
                  "BVH: shoulder X,Y,Z in the screen frame, mm (default: 45 cm in front of the "
                  "display, at its middle and 30 % of its height)")
      ->expected(3)
      ->delimiter(',');
  cmd->add_option("--upper-arm-mm", a->upper_mm, "BVH: shoulder to elbow, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--forearm-mm", a->fore_mm, "BVH: elbow to wrist, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--hand-mm", a->hand_mm, "BVH: wrist to index fingertip, mm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->callback([a, rate] {
    const auto motion = resolve_motion_tsv(a->session);
    const auto rec = acquisition::read_motion(motion);
    if (rec.latency_s.empty()) throw InputError(motion.string() + ": no samples to export");
    std::string content;
    if (a->format == "csv") {
      content = csv_text(rec);
    } else {
      const double hz =
          nominal_rate_hz(rec, rate->empty() ? std::nullopt : std::optional<double>(a->rate));
      const ResampledPath path = resample_path(rec, hz);
      if (a->format == "c3d") {
        const auto events = rec.paths.events_tsv();
        std::vector<acquisition::TargetEvent> targets;
        if (std::filesystem::exists(events)) {
          targets = acquisition::read_events(events);
        } else {
          std::cerr << "chaserig: warning: " << motion.string()
                    << ": no events file; the C3D has no target events\n";
        }
        content = c3d_bytes(path, targets);
      } else {
        BvhArm arm;
        arm.lengths = {1e-3 * a->upper_mm, 1e-3 * a->fore_mm, 1e-3 * a->hand_mm};
        arm.shoulder_m = a->shoulder_mm.empty()
                             ? default_shoulder(rec)
                             : Vec3{1e-3 * a->shoulder_mm[0], 1e-3 * a->shoulder_mm[1],
                                    1e-3 * a->shoulder_mm[2]};
        content = bvh_text(path, arm, motion.string());
      }
    }
    write_file_atomically(a->out, content);
    std::cout << "export    " << a->out << " (" << a->format << ")\n";
  });
}

}  // namespace chaserig::experiments
