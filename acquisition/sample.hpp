// One fingertip sample as every source delivers it, and the status of a read. Positions are in
// the source's capture frame until a calibration maps them into the screen frame (metres).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition {

struct Sample {
  TimeNs host_time_ns = 0;               // rig clock when the sample reached the host
  std::optional<TimeNs> device_time_ns;  // the device's own timestamp, where it has one
  std::uint64_t sequence = 0;            // per-source, +1 per sample: a gap is a drop
  std::array<double, 3> position_m{};    // fingertip
  bool valid = false;                    // false: the device reported no position (occluded)
};

enum class ReadStatus {
  Ok,           // `out` holds a new sample
  Timeout,      // nothing arrived within the timeout; try again
  EndOfStream,  // a finite source (replay) is exhausted
  Error,        // the device failed; Source::error() says why
};

const char* to_string(ReadStatus s);

}  // namespace chaserig::acquisition
