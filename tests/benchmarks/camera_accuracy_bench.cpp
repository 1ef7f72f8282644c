// The camera trackers' accuracy against the simulated fingertip they were rendered from: per
// seed, the subject seen by 640x480 cameras with distortion, blur 0.7 px and noise of 2 grey
// levels (MJPEG), re-tracked through the whole runner. mono: one camera, 10 s, the in-plane
// (2-D) error at the known plane, with the true camera model and pose; calibrated: the same
// through the calibration a user makes from the camera's own views (board, screen pattern);
// stereo: two cameras 0.2 m apart at 0.6 m, 6 s, the 3-D error with the fingertip moving
// 20 +- 30 mm before the screen. Prints RMS, worst and the frames with a sample per seed, then
// the worst over seeds.
//   bench_camera_accuracy [SEEDS=10] [FIRST=1] [mono|calibrated|stereo]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_runner.hpp"
#include "rendered_session.hpp"
#include "user_calibration.hpp"

namespace {

using namespace chaserig;

struct Errors {
  double rms = 0, max = 0, found = 0;
};

// `dims` 2: in-plane distance; 3: full 3-D.
Errors errors_of(const experiments::RunResult& result,
                 const std::vector<std::array<double, 3>>& truth, int dims) {
  const auto e =
      camera_test::track_errors(acquisition::read_motion(result.paths.motion_tsv()), truth, dims);
  return {e.rms_m, e.max_m, static_cast<double>(e.valid) / static_cast<double>(truth.size())};
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const int first = argc > 2 ? std::atoi(argv[2]) : 1;
  const std::string mode = argc > 3 ? argv[3] : "mono";
  const bool stereo = mode == "stereo";
  const auto dir = std::filesystem::temp_directory_path() / "chaserig_camera_accuracy";
  Errors worst{0, 0, 1};
  std::printf("%s: seed  rms_mm  max_mm  frames_with_sample\n", mode.c_str());
  for (int seed = first; seed < first + seeds; ++seed) {
    experiments::RunRequest req;
    req.dataset = dir / "runs";
    Errors e;
    if (stereo) {
      const auto r = camera_test::render_stereo_session(dir, camera_test::camera_at(0.15, -8, -0.2),
                                                        camera_test::camera_at(0.35, 8, -0.15),
                                                        static_cast<std::uint64_t>(seed), 6.0);
      req.device_uri = "stereo:?left=" + r.left_video.string() +
                       "&right=" + r.right_video.string() + "&stereo=" + r.stereo.string();
      req.display_file = r.display;
      req.calibration_file = r.calibration;
      e = errors_of(experiments::run_session(req), r.truth, 3);
    } else {
      const auto r = camera_test::render_session(dir, camera_test::default_scene(),
                                                 static_cast<std::uint64_t>(seed), 10.0,
                                                 [](std::size_t) { return false; });
      req.device_uri = "camera:" + r.video.string() + "?camera=" + r.camera.string();
      req.display_file = r.display;
      req.calibration_file = r.calibration;
      if (mode == "calibrated") {
        const auto user = camera_test::calibrate_from_views(
            dir / "user", camera_test::default_scene(), static_cast<unsigned>(seed));
        req.device_uri = "camera:" + r.video.string() + "?camera=" + user.camera.string();
        req.calibration_file = user.calibration;
      }
      e = errors_of(experiments::run_session(req), r.truth, 2);
    }
    std::printf("%4d  %6.3f  %6.3f  %.4f\n", seed, e.rms * 1e3, e.max * 1e3, e.found);
    worst = {std::max(worst.rms, e.rms), std::max(worst.max, e.max),
             std::min(worst.found, e.found)};
  }
  std::printf("worst %6.3f  %6.3f  %.4f\n", worst.rms * 1e3, worst.max * 1e3, worst.found);
  std::filesystem::remove_all(dir);
  return 0;
}
