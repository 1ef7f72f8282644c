// Checks every sample a device delivers before it is recorded: non-finite or out-of-range
// positions become invalid samples, time going backwards is refused, gaps and stalls are counted.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "acquisition/sample.hpp"

namespace chaserig::acquisition {

struct SampleGuardOptions {
  double max_abs_position_m = 10.0;     // beyond this a position is a device fault
  TimeNs stall_after_ns = 500'000'000;  // no sample for this long is a stall
};

// A time the device was gone, in seconds from the session start (to_s: the end, if it never
// came back).
struct DeviceAbsence {
  double from_s = 0.0, to_s = 0.0;
};

struct DeviceFaults {
  std::uint64_t non_finite = 0;      // NaN or infinite positions (recorded as n/a)
  std::uint64_t out_of_range = 0;    // |position| beyond the limit (recorded as n/a)
  std::uint64_t time_backwards = 0;  // samples older than the previous one (not recorded)
  std::uint64_t dropped = 0;         // samples missing from the sequence
  std::uint64_t stalls = 0;          // silences longer than the stall limit
  double longest_gap_s = 0.0;
  std::uint64_t disconnects = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t queue_overflow = 0;     // samples lost because the writer fell a whole queue behind
  std::vector<DeviceAbsence> absences;  // an unplugged device's gaps, each closed by its return
  bool any() const;
  nlohmann::json to_json() const;
};

class SampleGuard {
 public:
  explicit SampleGuard(SampleGuardOptions options = {}) : options_(options) {}

  // False: the sample must not be recorded (time went backwards). May clear `s.valid`.
  bool admit(Sample& s);
  // Called when a read timed out at rig time `now`: a silence past the limit counts as a stall.
  void note_silence(TimeNs now);
  void note_disconnect() { ++faults_.disconnects; }
  void note_reconnect() { ++faults_.reconnects; }
  std::uint64_t dropped_before_last() const { return last_gap_; }
  const DeviceFaults& faults() const { return faults_; }

 private:
  SampleGuardOptions options_;
  DeviceFaults faults_;
  std::optional<TimeNs> last_time_;
  std::optional<std::uint64_t> last_sequence_;
  std::uint64_t last_gap_ = 0;
  bool in_stall_ = false;
};

}  // namespace chaserig::acquisition
