// The latency test's core against a fake display and a fake 60 fps camera of known latency on a
// manual clock, and `chaserig camera-latency` without a camera: one clear error.
#include "experiments/camera_latency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "experiments/camera_latency_file.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/random.hpp"
#include "test_support.hpp"

namespace chaserig::experiments {
namespace {

using acquisition::ManualClock;
using acquisition::ReadStatus;
using acquisition::camera::Frame;

constexpr TimeNs kFrameNs = 16'666'667;  // 60 fps
constexpr TimeNs kLatencyNs = 47'000'000;

// Flips when asked, a refresh period after the last, as a vsynced swap blocks until then.
class FakeDisplay final : public FlashDisplay {
 public:
  explicit FakeDisplay(ManualClock& clock) : clock_(clock) {}
  TimeNs show(bool bright) override {
    clock_.advance_by(kFrameNs);
    flips_.push_back({clock_.now(), bright});
    return clock_.now();
  }
  // What the screen showed at `t`.
  bool bright_at(TimeNs t) const {
    bool bright = false;
    for (const auto& f : flips_) {
      if (f.time_ns <= t) bright = f.bright;
    }
    return bright;
  }

 private:
  struct Flip {
    TimeNs time_ns;
    bool bright;
  };
  ManualClock& clock_;
  std::vector<Flip> flips_;
};

// Frames every kFrameNs, stamped at the start of exposure, arriving 5 ms later; the patch (the
// middle of a 64x48 image of a dim room) is bright in a frame whose time is at least kLatencyNs
// after a bright flip. Grey noise of SD 3 levels on every pixel. Reading waits for the frame on
// the manual clock, or for the timeout when `stall_after_ns` has passed.
class FakeCamera final : public acquisition::camera::FrameTransport {
 public:
  FakeCamera(ManualClock& clock, const FakeDisplay& display, std::uint64_t seed)
      : clock_(clock), display_(display), rng_(seed) {}
  TimeNs stall_after_ns = INT64_MAX;
  bool sees_screen = true;

  void open(TimeNs) override {}
  ReadStatus read(Frame& out, TimeNs timeout_ns) override {
    const TimeNs time = static_cast<TimeNs>(next_) * kFrameNs;
    const TimeNs grab = time + 5'000'000;
    if (grab > clock_.now() + timeout_ns || time > stall_after_ns) {
      clock_.advance_by(timeout_ns);
      return ReadStatus::Timeout;
    }
    clock_.advance_to(grab);
    const bool lit = sees_screen && display_.bright_at(time - kLatencyNs);
    out.image = cv::Mat(48, 64, CV_8UC3);
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) {
        const bool patch = u >= 20 && u < 44 && v >= 12 && v < 36;
        const double base = patch ? (lit ? 200.0 : 30.0) : 60.0;
        const auto grey = cv::saturate_cast<std::uint8_t>(rng_.normal(base, 3.0));
        out.image.at<cv::Vec3b>(v, u) = {grey, grey, grey};
      }
    }
    out.time_ns = time;
    out.grab_ns = grab;
    out.number = next_++;
    return ReadStatus::Ok;
  }
  void close() override {}
  std::string error() const override { return ""; }
  bool live() const override { return true; }
  acquisition::camera::FrameStamp stamp() const override {
    return acquisition::camera::FrameStamp::Driver;
  }
  cv::Size size() const override { return {64, 48}; }
  double nominal_fps() const override { return 60.0; }
  acquisition::camera::TransportStats stats() const override { return {}; }
  std::string name() const override { return "fake-camera"; }

 private:
  ManualClock& clock_;
  const FakeDisplay& display_;
  Rng rng_;
  std::uint64_t next_ = 0;
};

LatencyResult measure(std::uint64_t seed) {
  ManualClock clock(0);
  FakeDisplay display(clock);
  FakeCamera camera(clock, display, seed + 100);
  LatencyOptions options;
  options.seed = seed;
  return measure_camera_latency(display, camera, clock, options);
}

TEST(CameraLatency, MedianIsTheKnownLatencyToWithinAFrame) {
  const LatencyResult r = measure(7);
  ASSERT_EQ(r.flashes.size(), 30u);
  EXPECT_EQ(r.summary.seen, 30);
  EXPECT_EQ(r.summary.missed, 0);
  // The first frame starting at or after flip + latency: latency <= measured < latency + a frame.
  const double known_ms = static_cast<double>(kLatencyNs) * 1e-6;
  const double frame_ms = static_cast<double>(kFrameNs) * 1e-6;
  EXPECT_GE(r.summary.min_ms, known_ms);
  EXPECT_LT(r.summary.max_ms, known_ms + frame_ms);
  EXPECT_NEAR(r.summary.median_ms, known_ms + 0.5 * frame_ms, 0.5 * frame_ms);
  EXPECT_NEAR(r.frame_period_ms, frame_ms, 1e-3);
  EXPECT_EQ(r.patch_pixels, 24 * 24);
  EXPECT_NEAR(r.dark_level, 30.0, 1.0);
  EXPECT_NEAR(r.bright_level, 200.0, 1.0);
  for (const auto& f : r.flashes) {
    EXPECT_GE(f.interval_s, 0.3);
    EXPECT_LT(f.interval_s, 0.7);
    EXPECT_GT(f.grab_ns, f.flip_ns);
  }
}

TEST(CameraLatency, SameSeedSameAnswer) {
  const LatencyResult a = measure(11), b = measure(11);
  ASSERT_EQ(a.flashes.size(), b.flashes.size());
  for (std::size_t i = 0; i < a.flashes.size(); ++i) {
    EXPECT_EQ(a.flashes[i].flip_ns, b.flashes[i].flip_ns);
    EXPECT_EQ(a.flashes[i].frame_ns, b.flashes[i].frame_ns);
  }
  EXPECT_EQ(a.summary.median_ms, b.summary.median_ms);
  EXPECT_NE(measure(12).flashes[0].flip_ns, a.flashes[0].flip_ns) << "the seed sets the intervals";
}

TEST(CameraLatency, CameraNotSeeingTheScreenIsRefusedSayingSo) {
  ManualClock clock(0);
  FakeDisplay display(clock);
  FakeCamera camera(clock, display, 1);
  camera.sees_screen = false;
  try {
    measure_camera_latency(display, camera, clock, LatencyOptions{});
    FAIL() << "no error";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("fake-camera: the camera does not see the flash"),
              std::string::npos)
        << e.what();
  }
}

// Frames stop after the levels are taken: every flash times out, and the test ends once more
// than half are missed, not at the end of all of them and never hanging.
TEST(CameraLatency, CameraThatStopsGivesTimeoutsNotAHang) {
  ManualClock clock(0);
  FakeDisplay display(clock);
  FakeCamera camera(clock, display, 1);
  camera.stall_after_ns = 1'600'000'000;
  try {
    measure_camera_latency(display, camera, clock, LatencyOptions{});
    FAIL() << "no error";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("16 of 30 flashes were not seen within 1000 ms"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(clock.now(), 40 * acquisition::kNsPerSecond);
}

TEST(CameraLatency, ResultFileHoldsEveryFlashAndTheSummary) {
  LatencySetup setup;
  setup.device = "camera:0";
  const auto j = latency_json(measure(7), setup);
  ASSERT_EQ(j.at("Flashes").size(), 30u);
  const auto& f = j.at("Flashes")[0];
  EXPECT_EQ(f.at("latency_ms").get<double>(),
            static_cast<double>(f.at("frame_time_ns").get<TimeNs>() -
                                f.at("flip_time_ns").get<TimeNs>()) *
                1e-6);
  EXPECT_EQ(j.at("Summary").at("Seen"), 30);
  EXPECT_EQ(j.at("Device"), "camera:0");
}

TEST(CameraLatency, SessionFolderGivesItsDerivativesPath) {
  EXPECT_EQ(session_latency_path("/d/sub-01/ses-2/"),
            "/d/derivatives/chaserig-latency/sub-01/ses-2/sub-01_ses-2_camera-latency.json");
  EXPECT_THROW(session_latency_path("/d/motion"), std::invalid_argument);
}

TEST(CameraLatency, CommandWithoutTheCameraNamesIt) {
  const auto r = testing_support::run_command(std::string(CHASERIG_EXE) +
                                              " camera-latency --device camera:99");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("chaserig: error: camera:99: no camera at /dev/video99"),
            std::string::npos)
      << r.output;
  const auto bad =
      testing_support::run_command(std::string(CHASERIG_EXE) + " camera-latency --device sim:");
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_NE(bad.output.find("--device: sim:: the latency test needs a live camera"),
            std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace chaserig::experiments
