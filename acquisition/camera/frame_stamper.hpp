// A live camera's frame times and numbers: the driver's buffer timestamp when it is on the rig
// clock (decided at the first frame), else the grab time; gaps in the times are dropped frames.
#pragma once

#include <cstdint>
#include <optional>

#include "acquisition/camera/frame_transport.hpp"

namespace chaserig::acquisition::camera {

class FrameStamper {
 public:
  explicit FrameStamper(double nominal_fps) : fps_(nominal_fps) {}

  struct Stamped {
    TimeNs time_ns = 0;
    std::uint64_t number = 0;  // counts the frames the camera dropped before this one
    std::uint64_t missed = 0;  // frames dropped just before this one
  };
  // `driver_ms`: the buffer timestamp VideoCapture reports (0 when it has none); `grab_ns`: the
  // rig clock when the frame was grabbed.
  Stamped stamp(double driver_ms, TimeNs grab_ns);
  FrameStamp source() const { return source_; }

 private:
  double fps_;
  FrameStamp source_ = FrameStamp::Grab;
  std::optional<TimeNs> previous_;
  std::uint64_t next_ = 0;
};

}  // namespace chaserig::acquisition::camera
