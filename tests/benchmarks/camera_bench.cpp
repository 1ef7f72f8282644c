// The camera driver's speed: the blob tracker on 640x480 with and without its predicted window
// (one core), the AprilTag fingertip on 1280x720 (two detector threads), on rendered frames of a
// moving marker; frames per second are the items processed per second of wall time. Also the
// raw video's encoding cost, MJPEG against FFV1.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "acquisition/camera/blob_detector.hpp"
#include "acquisition/camera/marker_tracker.hpp"
#include "acquisition/camera/tag_marker_detector.hpp"
#include "calibration/tag_render.hpp"
#include "camera_scene.hpp"

namespace {

using namespace chaserig;
using namespace chaserig::acquisition::camera;

constexpr int kFrames = 120;

// Two seconds at 60 fps of a 10 mm marker crossing the view, as the camera sees it.
const std::vector<cv::Mat>& blob_frames() {
  static const std::vector<cv::Mat> frames = [] {
    camera_test::SceneRenderer scene(camera_test::default_scene());
    std::vector<cv::Mat> out;
    for (int i = 0; i < kFrames; ++i) {
      const double t = i / 60.0;
      out.push_back(
          scene.render(camera_test::Disc{{0.05 + 0.2 * t, 0.1 + 0.05 * std::sin(3 * t)}}));
    }
    return out;
  }();
  return frames;
}

// A 15 mm-ish tag (36 px) moving over a 1280x720 grey frame.
const std::vector<cv::Mat>& tag_frames() {
  static const std::vector<cv::Mat> frames = [] {
    const calibration::TagFamily family("tag36h11");
    std::vector<cv::Mat> out;
    cv::RNG rng(3);
    for (int i = 0; i < kFrames; ++i) {
      cv::Mat grey(720, 1280, CV_8UC1, cv::Scalar(170));
      calibration::draw_tag(grey, family, 5, 200 + 6.5 * i, 300 + 40 * std::sin(i / 20.0), 36.0);
      cv::Mat noise(grey.size(), CV_16SC1);
      rng.fill(noise, cv::RNG::NORMAL, 0, 2);
      cv::Mat noisy;
      grey.convertTo(noisy, CV_16SC1);
      noisy += noise;
      noisy.convertTo(grey, CV_8UC1);
      cv::Mat bgr;
      cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
      out.push_back(bgr);
    }
    return out;
  }();
  return frames;
}

void run(benchmark::State& state, const std::vector<cv::Mat>& frames, MarkerTracker& tracker) {
  int i = 0, found = 0;
  for (auto _ : state) {
    const auto hit = tracker.track(frames[static_cast<std::size_t>(i % kFrames)], i / 60.0);
    found += hit.has_value();
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(i);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}

void BM_Blob640(benchmark::State& state) {
  const auto& frames = blob_frames();
  MarkerTracker tracker(std::make_unique<BlobDetector>(), state.range(0) == 1);
  run(state, frames, tracker);
}
BENCHMARK(BM_Blob640)->Arg(1)->Arg(0)->ArgName("window")->UseRealTime();

void BM_AprilTag1280(benchmark::State& state) {
  const auto& frames = tag_frames();
  TagMarkerOptions options;
  options.detector.threads = 2;
  options.id = 5;
  MarkerTracker tracker(std::make_unique<TagMarkerDetector>(options), state.range(0) == 1);
  run(state, frames, tracker);
}
BENCHMARK(BM_AprilTag1280)->Arg(1)->Arg(0)->ArgName("window")->UseRealTime();

// The raw video's encoding of 640x480 frames (one core): MJPEG, which the camera driver writes,
// against lossless FFV1; `psnr` is the decoded frames' fidelity to the rendered ones (dB).
void BM_EncodeRawVideo(benchmark::State& state) {
  const auto& frames = blob_frames();
  const bool ffv1 = state.range(0) == 1;
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string("chaserig_bench_encode") + (ffv1 ? ".mkv" : ".avi"));
  const int fourcc = ffv1 ? cv::VideoWriter::fourcc('F', 'F', 'V', '1')
                          : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, fourcc, 60.0, frames[0].size(), true);
  if (!writer.isOpened()) {
    state.SkipWithError("FFmpeg cannot write this codec");
    return;
  }
  int i = 0;
  for (auto _ : state) writer.write(frames[static_cast<std::size_t>(i++ % kFrames)]);
  writer.release();
  cv::VideoCapture reader(path.string(), cv::CAP_FFMPEG);
  cv::Mat decoded;
  double psnr = 0.0;
  int n = 0;
  for (; n < kFrames && reader.read(decoded); ++n)
    psnr += cv::PSNR(decoded, frames[static_cast<std::size_t>(n)]);
  state.counters["psnr"] = n > 0 ? psnr / n : 0.0;
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodeRawVideo)->Arg(0)->Arg(1)->ArgName("ffv1");

}  // namespace

BENCHMARK_MAIN();
