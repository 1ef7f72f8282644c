// Calibration benchmarks: AprilTag detection time per 1280x720 frame (1 and 2 threads, with and
// without decimation), and screen-pose accuracy against image noise (reported as counters).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <memory>

#include "../calibration/synthetic_camera.hpp"
#include "calibration/screen_pose.hpp"
#include "calibration/tag_detector.hpp"

namespace {
using namespace chaserig::calibration;

CameraModel hd_camera() {
  CameraModel camera;
  camera.width = 1280;
  camera.height = 720;
  camera.K = cv::Matx33d(1000, 0, 641, 0, 1000, 359, 0, 0, 1);
  camera.dist = {-0.1, 0.05, 0.0, 0.0, 0.0};
  return camera;
}

struct Scene {
  CameraModel camera = hd_camera();
  PatternLayout layout;
  cv::Mat texture;
  std::unique_ptr<synthetic::RayGrid> grid;
  Eigen::Matrix4d T_screen_from_camera;
};

// A 40-inch screen showing a 6 x 10 tag grid, seen from 1 m, slightly oblique.
const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    const DisplayGeometry display{1920, 1080, 0.8856, 0.4982};
    const TagFamily family("tag36h11");
    out.layout = layout_grid(display, family, fill_grid(display, family, 6, 10, 40));
    out.texture = render_layout(out.layout);
    out.grid = std::make_unique<synthetic::RayGrid>(out.camera, 2);
    const Eigen::Vector3d centre(0.44, 0.25, 0.0);
    out.T_screen_from_camera = synthetic::look_at(centre + Eigen::Vector3d(0.2, 0.1, 1.0), centre);
    return out;
  }();
  return s;
}

cv::Mat view(double noise_sigma, unsigned seed) {
  synthetic::RenderOptions options;
  options.noise_sigma = noise_sigma;
  options.seed = seed;
  const Scene& s = scene();
  return synthetic::render_view(*s.grid, s.layout, s.texture, s.T_screen_from_camera.inverse(),
                                options);
}

// Args: threads, decimate.
void BM_DetectTags1280x720(benchmark::State& state) {
  const cv::Mat image = view(2.0, 1);
  DetectorOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.decimate = static_cast<double>(state.range(1));
  const TagDetector detector(options);
  size_t found = 0;
  for (auto _ : state) {
    found = detector.detect(image).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["tags"] = static_cast<double>(found);
}
BENCHMARK(BM_DetectTags1280x720)
    ->ArgNames({"threads", "decimate"})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 2})
    ->Args({2, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Arg: image noise sigma in grey levels. Counters: mean error over 4 noise seeds.
void BM_ScreenPoseAccuracyVsNoise(benchmark::State& state) {
  const double noise = static_cast<double>(state.range(0));
  DetectorOptions options;
  options.decimate = 1.0;
  const TagDetector detector(options);
  const Scene& s = scene();
  double position_mm = 0.0, rotation_deg = 0.0, rms_mm = 0.0;
  int runs = 0;
  for (auto _ : state) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const ScreenPose pose =
          estimate_screen_pose(s.camera, s.layout, {detector.detect(view(noise, seed))});
      position_mm += 1e3 * (pose.T_screen_from_camera.topRightCorner<3, 1>() -
                            s.T_screen_from_camera.topRightCorner<3, 1>())
                               .norm();
      const Eigen::Matrix3d d = pose.T_screen_from_camera.topLeftCorner<3, 3>().transpose() *
                                s.T_screen_from_camera.topLeftCorner<3, 3>();
      rotation_deg += Eigen::AngleAxisd(d).angle() * 180.0 / M_PI;
      rms_mm += pose.rms_mm;
      ++runs;
    }
  }
  state.counters["position_err_mm"] = position_mm / runs;
  state.counters["rotation_err_deg"] = rotation_deg / runs;
  state.counters["residual_rms_mm"] = rms_mm / runs;
}
BENCHMARK(BM_ScreenPoseAccuracyVsNoise)
    ->ArgName("noise_grey")
    ->Arg(0)
    ->Arg(2)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
