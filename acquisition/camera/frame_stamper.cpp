// Choosing the frame clock, and counting drops from the gaps between frame times.
#include "acquisition/camera/frame_stamper.hpp"

#include <cmath>
#include <cstdlib>

namespace chaserig::acquisition::camera {
namespace {
constexpr TimeNs kPlausibleStamp = kNsPerSecond;  // a driver stamp this near the grab is ours
}

FrameStamper::Stamped FrameStamper::stamp(double driver_ms, TimeNs grab_ns) {
  const TimeNs driver = ns_from_seconds(driver_ms * 1e-3);
  if (!previous_) {
    source_ = driver_ms > 0 && std::llabs(grab_ns - driver) < kPlausibleStamp ? FrameStamp::Driver
                                                                              : FrameStamp::Grab;
  }
  Stamped s;
  s.time_ns = source_ == FrameStamp::Driver ? driver : grab_ns;
  if (previous_ && fps_ > 0) {
    // A gap of more than half a period beyond one frame is a frame the camera dropped.
    const double periods = seconds_from_ns(s.time_ns - *previous_) * fps_;
    s.missed = static_cast<std::uint64_t>(std::max(0.0, std::round(periods) - 1.0));
  }
  next_ += s.missed;
  s.number = next_++;
  previous_ = s.time_ns;
  return s;
}

}  // namespace chaserig::acquisition::camera
