// One fingertip sample as every source delivers it, what else a device may measure with it, and
// the status of a read. Positions are in the source's capture frame until a calibration maps them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition {

struct Sample {
  TimeNs host_time_ns = 0;               // rig clock: when the sample was taken (or arrived)
  std::optional<TimeNs> device_time_ns;  // the device's own timestamp, where it has one
  std::uint64_t sequence = 0;            // per-source, +1 per sample: a gap is a drop
  std::array<double, 3> position_m{};    // fingertip
  bool valid = false;                    // false: the device reported no position (occluded)
  // What some devices measure beside the position; a driver declares which (SampleChannels).
  std::optional<std::array<double, 4>> orientation;  // unit quaternion w, x, y, z
  std::optional<double> pressure;                    // 0-1 of the device's range
  std::optional<std::array<double, 2>> tilt;         // a pen's x and y tilt, in tilt_units
  std::optional<bool> tip, in_range, touch;          // pen tip down, pen in range, touching
  std::optional<double> quality;                     // tracking quality, in the declared units
  std::optional<TimeNs> arrival_time_ns;             // rig clock when the data reached the host
  // Set by the pipeline when a calibration maps `position_m` into the screen frame: the position
  // as the device reported it, kept so the session holds the uncalibrated data too.
  std::optional<std::array<double, 3>> capture_position_m;
};

// The channels a driver delivers beyond latency and fingertip position, so the session files
// (channels.tsv, motion.tsv) carry exactly them.
struct SampleChannels {
  bool device_time = false;
  bool orientation = false;
  bool pressure = false;
  bool tilt = false;
  std::string tilt_units = "deg";  // "n/a": the device's logical units (no angle unit given)
  bool tip = false, in_range = false, touch = false;
  bool quality = false;
  std::string quality_units = "n/a";
  std::string quality_description = "tracking quality";
  bool arrival_time = false;
  bool capture_position = false;  // the pipeline sets it when a calibration maps positions
  bool any() const {
    return device_time || arrival_time || orientation || pressure || tilt || tip || in_range ||
           touch || quality || capture_position;
  }
};

enum class ReadStatus {
  Ok,           // `out` holds a new sample
  Timeout,      // nothing arrived within the timeout; try again
  EndOfStream,  // a finite source (replay) is exhausted
  Error,        // the device failed; Source::error() says why
};

const char* to_string(ReadStatus s);

}  // namespace chaserig::acquisition
