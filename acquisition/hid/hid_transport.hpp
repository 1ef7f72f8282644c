// Where HID reports come from: hidraw through hidapi on a live device, or a recording replayed
// on the rig clock. Each report carries the rig-clock time at which it arrived.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "acquisition/clock.hpp"
#include "acquisition/device_scheme.hpp"
#include "acquisition/hid/hid_recording.hpp"
#include "acquisition/sample.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition::hid {

struct ArrivedReport {
  TimeNs arrival_ns = 0;  // rig clock
  std::vector<std::uint8_t> bytes;
};

class Transport {
 public:
  virtual ~Transport() = default;
  // Opens the device (again, after a failure) and returns its identity and report descriptor;
  // throws chaserig::DeviceError. `origin_ns` is the session start on the rig clock.
  virtual DeviceIdentity open(TimeNs origin_ns) = 0;
  // Ok with `out` filled, Timeout, EndOfStream (a recording's end) or Error (see error()).
  virtual ReadStatus read(ArrivedReport& out, TimeNs timeout_ns) = 0;
  virtual void close() = 0;
  virtual std::string error() const = 0;
  virtual bool live() const = 0;  // a device, whose reports are kept as the raw capture
  // After a read error: waits up to `timeout_ns` for an unplugged device to be back (see
  // Source::await_return); a recording never leaves.
  virtual DeviceReturn await_return(TimeNs /*timeout_ns*/) { return DeviceReturn::NotExpected; }
};

// hidapi on the hidraw backend (the kernel driver keeps working): `vid:pid[:serial]` picks the
// interface whose top-level usage is the pen (prefer_pen) or touch screen, `path` a hidraw node.
struct HidapiTarget {
  std::uint16_t vid = 0, pid = 0;
  std::string serial;
  std::string path;  // /dev/hidrawN; when set, vid and pid are not used
  bool prefer_touch = false;
};
std::unique_ptr<Transport> hidapi_transport(const HidapiTarget& target, Clock& clock);
// Every HID interface plugged in now (`hid:VID:PID[:SERIAL]`), digitizers marked usable, with
// the udev rule to print when one cannot be opened.
std::vector<FoundDevice> discover_hidapi();

// A recording's reports on the rig clock: each at origin + its recorded time (a manual clock
// jumps there, so a replay runs as fast as it can).
std::unique_ptr<Transport> recording_transport(Recording recording, Clock& clock);

}  // namespace chaserig::acquisition::hid
