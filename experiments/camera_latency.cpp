// The latency test's procedure: the patch's dark and bright levels, the image region that changes
// with it, then seeded flashes, each timed from its flip to the first frame past the midpoint.
#include "experiments/camera_latency.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "fitting/core/errors.hpp"
#include "fitting/core/random.hpp"
#include "fitting/core/statistics.hpp"

namespace chaserig::experiments {
namespace {

using acquisition::ReadStatus;
using acquisition::camera::Frame;
using acquisition::camera::FrameTransport;

// Short reads, so a deadline is kept to within this even when frames stop.
constexpr TimeNs kReadSliceNs = 50'000'000;

std::string milliseconds_text(double ms) {
  std::string text = std::to_string(static_cast<long>(std::lround(ms)));
  text += " ms";
  return text;
}

cv::Mat grey_of(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  return grey;
}

class FrameReader {
 public:
  FrameReader(FrameTransport& camera, acquisition::Clock& clock) : camera_(camera), clock_(clock) {}

  // Reads frames until `deadline` or until `on_frame` returns true (then true).
  bool read_until(TimeNs deadline, const std::function<bool(const Frame&)>& on_frame) {
    Frame frame;
    while (clock_.now() < deadline) {
      const TimeNs slice = std::min(kReadSliceNs, deadline - clock_.now());
      const ReadStatus status = camera_.read(frame, slice);
      if (status == ReadStatus::Timeout) continue;
      if (status == ReadStatus::Error) {
        std::string message = camera_.name();
        message += ": the camera failed during the latency test: ";
        message += camera_.error();
        throw DeviceError(message);
      }
      if (status == ReadStatus::EndOfStream) {
        std::string message = camera_.name();
        message += ": the camera's stream ended during the latency test";
        throw DeviceError(message);
      }
      note_interval(frame);
      if (on_frame(frame)) return true;
    }
    return false;
  }

  // The median frame interval, an interval over n frame numbers counted as n periods.
  double period_ms() const { return intervals_ms_.empty() ? 0.0 : median(intervals_ms_); }

 private:
  void note_interval(const Frame& frame) {
    if (last_ && frame.number > last_number_) {
      const double frames = static_cast<double>(frame.number - last_number_);
      intervals_ms_.push_back(static_cast<double>(frame.time_ns - last_time_) * 1e-6 / frames);
    }
    last_ = true;
    last_number_ = frame.number;
    last_time_ = frame.time_ns;
  }

  FrameTransport& camera_;
  acquisition::Clock& clock_;
  bool last_ = false;
  std::uint64_t last_number_ = 0;
  TimeNs last_time_ = 0;
  std::vector<double> intervals_ms_;
};

// The mean grey image of the frames in [settle, settle + level) after showing `bright`.
cv::Mat mean_image(FlashDisplay& display, bool bright, FrameReader& reader, const LatencyOptions& o,
                   const std::string& camera) {
  const TimeNs shown = display.show(bright);
  const TimeNs from = shown + acquisition::ns_from_seconds(o.settle_s);
  reader.read_until(from, [](const Frame&) { return false; });
  cv::Mat sum;
  int count = 0;
  reader.read_until(from + acquisition::ns_from_seconds(o.level_s), [&](const Frame& f) {
    cv::Mat grey;
    grey_of(f.image).convertTo(grey, CV_64F);
    if (sum.empty()) sum = cv::Mat::zeros(grey.size(), CV_64F);
    if (grey.size() != sum.size()) {
      std::string message = camera;
      message += ": the frame size changed during the latency test";
      throw DeviceError(message);
    }
    sum += grey;
    ++count;
    return false;
  });
  if (count == 0) {
    std::string message = camera;
    message += ": no frames arrived within ";
    message += milliseconds_text((o.settle_s + o.level_s) * 1e3);
    message += " of showing the ";
    message += bright ? "bright" : "dark";
    message += " patch (is the camera streaming?)";
    throw DeviceError(message);
  }
  return sum / count;
}

void check(const LatencyOptions& o) {
  if (o.flashes < 1) throw std::invalid_argument("latency test: flashes must be at least 1");
  if (!(o.min_interval_s > 0 && o.max_interval_s >= o.min_interval_s)) {
    throw std::invalid_argument("latency test: the flash intervals must be 0 < min <= max");
  }
  if (!(o.timeout_s > 0 && o.settle_s >= 0 && o.level_s > 0)) {
    throw std::invalid_argument("latency test: timeout and level time must be positive");
  }
}

LatencySummary summarise(const std::vector<FlashMeasurement>& flashes) {
  LatencySummary s;
  std::vector<double> ms;
  for (const auto& f : flashes) {
    if (f.seen) ms.push_back(static_cast<double>(f.latency_ns()) * 1e-6);
  }
  s.seen = static_cast<int>(ms.size());
  s.missed = static_cast<int>(flashes.size()) - s.seen;
  if (ms.empty()) return s;
  s.median_ms = median(ms);
  s.p25_ms = percentile(ms, 25.0);
  s.p75_ms = percentile(ms, 75.0);
  s.min_ms = *std::min_element(ms.begin(), ms.end());
  s.max_ms = *std::max_element(ms.begin(), ms.end());
  double mean = 0;
  for (double v : ms) mean += v;
  mean /= static_cast<double>(ms.size());
  double ss = 0;
  for (double v : ms) ss += (v - mean) * (v - mean);
  s.sd_ms = ms.size() > 1 ? std::sqrt(ss / static_cast<double>(ms.size() - 1)) : 0.0;
  return s;
}

}  // namespace

LatencyResult measure_camera_latency(FlashDisplay& display, FrameTransport& camera,
                                     acquisition::Clock& clock, const LatencyOptions& o) {
  check(o);
  const std::string name = camera.name();
  FrameReader reader(camera, clock);
  LatencyResult result;

  // The region is what changes between the dark and the bright screen, so the camera may see
  // the monitor anywhere in its view, with the room around it.
  const cv::Mat dark = mean_image(display, false, reader, o, name);
  const cv::Mat bright = mean_image(display, true, reader, o, name);
  cv::Mat difference;
  cv::Mat(bright - dark).convertTo(difference, CV_8U);
  cv::Mat mask;
  cv::threshold(difference, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  result.patch_pixels = cv::countNonZero(mask);
  if (result.patch_pixels > 0) {
    result.dark_level = cv::mean(dark, mask)[0];
    result.bright_level = cv::mean(bright, mask)[0];
  }
  if (result.bright_level - result.dark_level < kMinContrast) {
    std::string message = name;
    message +=
        ": the camera does not see the flash: the brightest change between the dark and "
        "the bright patch is ";
    message +=
        std::to_string(static_cast<int>(std::lround(result.bright_level - result.dark_level)));
    message += " grey levels (needs ";
    message += std::to_string(static_cast<int>(kMinContrast));
    message += "); point the camera at the monitor, or fix its exposure";
    throw DeviceError(message);
  }
  const double threshold = result.threshold();
  const auto level = [&](const Frame& f) { return cv::mean(grey_of(f.image), mask)[0]; };

  Rng rng(o.seed);
  const TimeNs timeout = acquisition::ns_from_seconds(o.timeout_s);
  for (int i = 1; i <= o.flashes; ++i) {
    FlashMeasurement m;
    m.index = i;
    m.interval_s = rng.uniform(o.min_interval_s, o.max_interval_s);
    const TimeNs dark_from = display.show(false);
    reader.read_until(dark_from + acquisition::ns_from_seconds(m.interval_s),
                      [](const Frame&) { return false; });
    m.flip_ns = display.show(true);
    // A frame that reached us before the flip was visible cannot have seen it, however bright.
    m.seen = reader.read_until(m.flip_ns + timeout, [&](const Frame& f) {
      if (f.grab_ns <= m.flip_ns) return false;
      ++m.frames_read;
      if (level(f) < threshold) return false;
      m.frame_ns = f.time_ns;
      m.grab_ns = f.grab_ns;
      m.frame_number = f.number;
      return true;
    });
    result.flashes.push_back(m);
    const int missed =
        i - static_cast<int>(std::count_if(result.flashes.begin(), result.flashes.end(),
                                           [](const FlashMeasurement& f) { return f.seen; }));
    if (2 * missed > o.flashes) {
      std::string message = name;
      message += ": ";
      message += std::to_string(missed);
      message += " of ";
      message += std::to_string(o.flashes);
      message += " flashes were not seen within ";
      message += milliseconds_text(o.timeout_s * 1e3);
      message += " of their flip (the last: ";
      message += std::to_string(m.frames_read);
      message +=
          " frames arrived after it); is the camera still streaming and pointed at "
          "the monitor?";
      throw DeviceError(message);
    }
  }
  display.show(false);
  result.frame_period_ms = reader.period_ms();
  result.summary = summarise(result.flashes);
  return result;
}

}  // namespace chaserig::experiments
