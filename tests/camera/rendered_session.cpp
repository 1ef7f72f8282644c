// The simulated session through `chaserig run`'s own runner, then its video frame by frame.
#include "rendered_session.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::camera_test {
namespace fs = std::filesystem;

namespace {

// A fresh folder with the display and the calibration of `camera` (its true pose).
void prepare(const fs::path& dir, const SceneOptions& camera, fs::path& display,
             fs::path& calibration) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  display = dir / "display.json";
  write_json_atomically(
      display, {{"width_px", 1000}, {"height_px", 600}, {"width_m", 0.5}, {"height_m", 0.3}});
  calibration::CalibrationFile calib;
  calib.kind = "screen";
  calib.T_screen_from_capture = camera.T_screen_from_camera;
  calib.created = calibration::utc_now_iso8601();
  calib.device = "rendered";
  calibration = dir / "calib.json";
  calibration::write_calibration(calibration.string(), calib);
}

// The simulated subject at 60 Hz, hovering `hover_m` before the screen.
std::vector<std::array<double, 3>> subject_path(const fs::path& dir, const fs::path& display,
                                                double hover_m, std::uint64_t seed,
                                                double seconds) {
  experiments::RunRequest sim;
  sim.device_uri = "sim:?rate=60&noise_mm=0&hover_mm=" + std::to_string(hover_m * 1e3);
  sim.dataset = dir / "sim";
  sim.duration_s = seconds;
  sim.seed = seed;
  sim.display_file = display;
  const auto path = acquisition::read_motion(experiments::run_session(sim).paths.motion_tsv());
  return {path.finger_m.begin(), path.finger_m.end()};
}

}  // namespace

RenderedSession render_session(const fs::path& dir, const SceneOptions& scene, std::uint64_t seed,
                               double seconds, const std::function<bool(std::size_t)>& hidden) {
  RenderedSession out;
  out.dir = dir;
  prepare(dir, scene, out.display, out.calibration);
  out.camera = dir / "camera.json";
  calibration::write_camera(out.camera.string(), scene.camera);
  out.truth = subject_path(dir, out.display, scene.plane_m, seed, seconds);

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

RenderedStereo render_stereo_session(const fs::path& dir, const SceneOptions& left,
                                     const SceneOptions& right, std::uint64_t seed,
                                     double seconds) {
  RenderedStereo out;
  out.dir = dir;
  prepare(dir, left, out.display, out.calibration);
  const auto path = subject_path(dir, out.display, 0.02, seed, seconds);
  SceneRenderer l(left), r(right);
  std::vector<cv::Mat> lf, rf;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double z = 0.02 + 0.03 * std::sin(2 * M_PI * static_cast<double>(k) / 180.0);
    out.truth.push_back({path[k][0], path[k][1], z});
    const Disc disc{{path[k][0], path[k][1]}, 0.010, {235, 235, 235}, z};
    lf.push_back(l.render(disc));
    rf.push_back(r.render(disc));
  }
  out.left_video = dir / "left.avi";
  out.right_video = dir / "right.avi";
  write_video(out.left_video, lf, 60.0);
  write_video(out.right_video, rf, 60.0);
  // x_right = R x_left + T from the true poses.
  const Eigen::Matrix4d right_from_left =
      right.T_screen_from_camera.inverse() * left.T_screen_from_camera;
  nlohmann::json R = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    R.push_back({right_from_left(i, 0), right_from_left(i, 1), right_from_left(i, 2)});
  }
  const fs::path lc = dir / "left_camera.json", rc = dir / "right_camera.json";
  calibration::write_camera(lc.string(), left.camera);
  calibration::write_camera(rc.string(), right.camera);
  out.stereo = dir / "stereo.json";
  write_json_atomically(
      out.stereo, {{"left", read_json_file(lc)},
                   {"right", read_json_file(rc)},
                   {"R", R},
                   {"T", {right_from_left(0, 3), right_from_left(1, 3), right_from_left(2, 3)}},
                   {"rms_px", 0.0}});
  return out;
}

TrackErrors track_errors(const acquisition::MotionRecording& recorded,
                         const std::vector<std::array<double, 3>>& truth, int dims) {
  TrackErrors e;
  double sum2 = 0.0;
  for (std::size_t k = 0; k < recorded.finger_m.size() && k < truth.size(); ++k) {
    if (!recorded.valid[k]) continue;
    double e2 = 0.0;
    for (int i = 0; i < dims; ++i) e2 += std::pow(recorded.finger_m[k][i] - truth[k][i], 2);
    sum2 += e2;
    e.max_m = std::max(e.max_m, std::sqrt(e2));
    ++e.valid;
  }
  e.rms_m = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(e.valid, 1)));
  return e;
}

}  // namespace chaserig::camera_test
