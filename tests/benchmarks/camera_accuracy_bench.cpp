// The camera tracker's accuracy against the simulated fingertip it was rendered from: for each
// seed, 10 s of the subject seen by a 640x480 camera with distortion, blur 0.7 px and noise of
// 2 grey levels, re-tracked by `camera:` through the whole runner. Prints the in-plane RMS and
// worst error and the frames with a sample, per seed and the worst over seeds.
//   bench_camera_accuracy [SEEDS=10] [FIRST=1]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_runner.hpp"
#include "rendered_session.hpp"

int main(int argc, char** argv) {
  using namespace chaserig;
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const int first = argc > 2 ? std::atoi(argv[2]) : 1;
  const auto dir = std::filesystem::temp_directory_path() / "chaserig_camera_accuracy";
  double worst_rms = 0, worst_max = 0, worst_found = 1;
  std::printf("seed  rms_mm  max_mm  frames_with_sample\n");
  for (int seed = first; seed < first + seeds; ++seed) {
    const auto r = camera_test::render_session(dir, camera_test::default_scene(),
                                               static_cast<std::uint64_t>(seed), 10.0,
                                               [](std::size_t) { return false; });
    experiments::RunRequest req;
    req.device_uri = "camera:" + r.video.string() + "?camera=" + r.camera.string();
    req.dataset = dir / "runs";
    req.display_file = r.display;
    req.calibration_file = r.calibration;
    const auto rec = acquisition::read_motion(experiments::run_session(req).paths.motion_tsv());
    double sum2 = 0, max = 0;
    std::size_t valid = 0;
    for (std::size_t k = 0; k < rec.finger_m.size() && k < r.truth.size(); ++k) {
      if (!rec.valid[k]) continue;
      const double e =
          std::hypot(rec.finger_m[k][0] - r.truth[k][0], rec.finger_m[k][1] - r.truth[k][1]);
      sum2 += e * e;
      max = std::max(max, e);
      ++valid;
    }
    const double rms = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(valid, 1)));
    const double found = static_cast<double>(valid) / static_cast<double>(r.truth.size());
    std::printf("%4d  %6.3f  %6.3f  %.4f\n", seed, rms * 1e3, max * 1e3, found);
    worst_rms = std::max(worst_rms, rms);
    worst_max = std::max(worst_max, max);
    worst_found = std::min(worst_found, found);
  }
  std::printf("worst %6.3f  %6.3f  %.4f\n", worst_rms * 1e3, worst_max * 1e3, worst_found);
  std::filesystem::remove_all(dir);
  return 0;
}
