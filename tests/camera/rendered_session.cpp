// The simulated session through `chaserig run`'s own runner, then its video frame by frame.
#include "rendered_session.hpp"

#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::camera_test {
namespace fs = std::filesystem;

RenderedSession render_session(const fs::path& dir, const SceneOptions& scene, std::uint64_t seed,
                               double seconds, const std::function<bool(std::size_t)>& hidden) {
  RenderedSession out;
  out.dir = dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  out.display = dir / "display.json";
  write_json_atomically(
      out.display, {{"width_px", 1000}, {"height_px", 600}, {"width_m", 0.5}, {"height_m", 0.3}});
  out.camera = dir / "camera.json";
  calibration::write_camera(out.camera.string(), scene.camera);
  calibration::CalibrationFile calib;
  calib.kind = "screen";
  calib.T_screen_from_capture = scene.T_screen_from_camera;
  calib.created = calibration::utc_now_iso8601();
  calib.device = "rendered";
  out.calibration = dir / "calib.json";
  calibration::write_calibration(out.calibration.string(), calib);

  experiments::RunRequest sim;
  sim.device_uri = "sim:?rate=60&noise_mm=0&hover_mm=" + std::to_string(scene.plane_m * 1e3);
  sim.dataset = dir / "sim";
  sim.duration_s = seconds;
  sim.seed = seed;
  sim.display_file = out.display;
  out.truth = acquisition::read_motion(experiments::run_session(sim).paths.motion_tsv()).finger_m;

  SceneRenderer renderer(scene);
  std::vector<cv::Mat> frames;
  for (std::size_t k = 0; k < out.truth.size(); ++k) {
    const auto& p = out.truth[k];
    frames.push_back(renderer.render(hidden(k) ? std::nullopt : std::optional(Disc{{p[0], p[1]}})));
  }
  out.video = dir / "fingertip.avi";
  write_video(out.video, frames, 60.0);
  return out;
}

}  // namespace chaserig::camera_test
