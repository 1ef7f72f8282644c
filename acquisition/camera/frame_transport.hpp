// Where camera frames come from: a V4L2 camera through OpenCV's VideoCapture (a grab thread,
// a bounded queue) or a video file. Each frame carries its rig-clock time and its number.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/clock.hpp"
#include "acquisition/sample.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition::camera {

struct Frame {
  cv::Mat image;             // 8-bit BGR (or grey)
  TimeNs time_ns = 0;        // rig clock: start of exposure where the driver says, else the grab
  TimeNs grab_ns = 0;        // rig clock when the frame reached us
  std::uint64_t number = 0;  // from 0 at open, counting the frames the camera or queue dropped
};

// How frame times were obtained, written into _events.json.
enum class FrameStamp {
  Driver,  // the V4L2 buffer timestamp (monotonic, the rig clock's own)
  Grab,    // the rig clock when the grab returned (the driver gave no usable timestamp)
  File,    // the video file's own frame times (or a raw capture's frame table)
};
const char* to_string(FrameStamp s);

struct TransportStats {
  std::uint64_t frames = 0;          // delivered
  std::uint64_t camera_dropped = 0;  // gaps in the driver's timestamps
  std::uint64_t queue_dropped = 0;   // frames the bounded queue had no room for
};

class FrameTransport {
 public:
  virtual ~FrameTransport() = default;
  // Opens the camera or file (again, after a failure); throws chaserig::DeviceError naming it.
  // Frame times count from `origin_ns` (the session start) for a file.
  virtual void open(TimeNs origin_ns) = 0;
  // Ok with `out` filled, Timeout, EndOfStream (a file's last frame was delivered) or Error.
  virtual ReadStatus read(Frame& out, TimeNs timeout_ns) = 0;
  virtual void close() = 0;
  virtual std::string error() const = 0;
  virtual bool live() const = 0;
  virtual FrameStamp stamp() const = 0;
  virtual cv::Size size() const = 0;       // valid once open
  virtual double nominal_fps() const = 0;  // 0 when unknown
  virtual TransportStats stats() const = 0;
  virtual std::string name() const = 0;  // "/dev/video0", a file path
  // After a read error: waits up to `timeout_ns` for an unplugged camera to be back (see
  // Source::await_return); a file never leaves.
  virtual DeviceReturn await_return(TimeNs /*timeout_ns*/) { return DeviceReturn::NotExpected; }
};

// A raw capture's frame table: each stored frame's number (counting the frames the camera
// dropped) and time in ns from the session start.
struct FrameTable {
  std::vector<std::uint64_t> numbers;
  std::vector<TimeNs> times_ns;
};

// A video file: frames at the times of `table` (a raw capture's) or else at the container's
// presentation times, on the rig clock from origin (a manual clock jumps there, so re-tracking a
// file runs as fast as it can).
std::unique_ptr<FrameTransport> video_file_transport(const std::string& path, Clock& clock,
                                                     std::optional<FrameTable> table);

struct CameraSettings {
  int width = 0, height = 0;  // 0: the camera's default
  double fps = 0;
  std::optional<double> exposure;  // V4L2 exposure_time_absolute (units of 100 us): manual
  std::string fourcc;              // pixel format, e.g. MJPG, YUYV; empty: the camera's default
};
// /dev/videoN through VideoCapture's V4L2 backend, grabbed on a thread of its own.
std::unique_ptr<FrameTransport> v4l2_transport(int index, const CameraSettings& settings,
                                               Clock& clock);

}  // namespace chaserig::acquisition::camera
