// The display-to-capture latency test's measuring core: flashes on a display, a camera looking at
// it, and for each flash the first frame that sees it. Free of windows and hardware, so testable.
#pragma once

#include <cstdint>
#include <vector>

#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/clock.hpp"

namespace chaserig::experiments {

using acquisition::TimeNs;

// What the test flashes: a patch shown dark or bright. Returns the rig-clock time the flip that
// shows it became visible (the presenter's flip stamp).
class FlashDisplay {
 public:
  virtual ~FlashDisplay() = default;
  virtual TimeNs show(bool bright) = 0;
};

struct LatencyOptions {
  int flashes = 30;
  std::uint64_t seed = 1;
  double min_interval_s = 0.3, max_interval_s = 0.7;  // dark time before each flash
  double timeout_s = 1.0;                             // a flash not seen by then is missed
  double settle_s = 0.5;  // before the dark and bright levels are taken (auto exposure, queue)
  double level_s = 0.25;  // frames averaged for each level
};

struct FlashMeasurement {
  int index = 0;          // from 1
  double interval_s = 0;  // dark time before it
  TimeNs flip_ns = 0;
  bool seen = false;
  TimeNs frame_ns = 0;  // the first frame that saw it: its stamp and arrival, rig clock
  TimeNs grab_ns = 0;
  std::uint64_t frame_number = 0;
  int frames_read = 0;  // after the flip, up to and including that frame
  TimeNs latency_ns() const { return frame_ns - flip_ns; }
};

struct LatencySummary {
  int seen = 0, missed = 0;
  double median_ms = 0, p25_ms = 0, p75_ms = 0, sd_ms = 0, min_ms = 0, max_ms = 0;
};

struct LatencyResult {
  double dark_level = 0, bright_level = 0;  // mean grey level (0-255) of the patch in the image
  int patch_pixels = 0;                     // image pixels found to change with the flash
  double frame_period_ms = 0;               // median of the frame intervals, drops counted out
  std::vector<FlashMeasurement> flashes;
  LatencySummary summary;
  double threshold() const { return 0.5 * (dark_level + bright_level); }
};

// The fewest grey levels between the dark and the bright patch that count as seeing it.
inline constexpr double kMinContrast = 20.0;

// Runs the test. Throws chaserig::DeviceError, naming the camera, when it fails, its stream ends,
// it does not see the patch change, or more than half the flashes are missed (each given
// `timeout_s`, so a camera that stops delivering cannot hang the test); std::invalid_argument for
// options out of range. Waits only by reading frames, so a manual clock the camera advances runs
// it at once.
LatencyResult measure_camera_latency(FlashDisplay& display,
                                     acquisition::camera::FrameTransport& camera,
                                     acquisition::Clock& clock, const LatencyOptions& options);

}  // namespace chaserig::experiments
