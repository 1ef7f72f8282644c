// Sample validation and fault counting for the recorder.
#include "acquisition/sample_guard.hpp"

#include <algorithm>
#include <cmath>

namespace chaserig::acquisition {

bool DeviceFaults::any() const {
  return non_finite || out_of_range || time_backwards || dropped || stalls || disconnects ||
         queue_overflow;
}

nlohmann::json DeviceFaults::to_json() const {
  return {{"NonFinite", non_finite},
          {"OutOfRange", out_of_range},
          {"TimeBackwards", time_backwards},
          {"Dropped", dropped},
          {"Stalls", stalls},
          {"LongestGap_s", longest_gap_s},
          {"Disconnects", disconnects},
          {"Reconnects", reconnects},
          {"QueueOverflow", queue_overflow},
          {"Absences_s", [&] {
             auto a = nlohmann::json::array();
             for (const DeviceAbsence& g : absences) a.push_back({g.from_s, g.to_s});
             return a;
           }()}};
}

bool SampleGuard::admit(Sample& s) {
  if (last_time_ && s.host_time_ns < *last_time_) {
    ++faults_.time_backwards;
    return false;
  }
  if (last_time_) {
    faults_.longest_gap_s =
        std::max(faults_.longest_gap_s, seconds_from_ns(s.host_time_ns - *last_time_));
  }
  last_gap_ = 0;
  if (last_sequence_ && s.sequence > *last_sequence_ + 1) {
    last_gap_ = s.sequence - *last_sequence_ - 1;
    faults_.dropped += last_gap_;
  }
  last_time_ = s.host_time_ns;
  last_sequence_ = s.sequence;
  in_stall_ = false;
  if (s.valid) {
    for (double v : s.position_m) {
      if (!std::isfinite(v)) {
        ++faults_.non_finite;
        s.valid = false;
        break;
      }
      if (std::abs(v) > options_.max_abs_position_m) {
        ++faults_.out_of_range;
        s.valid = false;
        break;
      }
    }
  }
  return true;
}

void SampleGuard::note_silence(TimeNs now) {
  if (!last_time_ || in_stall_) return;
  if (now - *last_time_ >= options_.stall_after_ns) {
    ++faults_.stalls;
    in_stall_ = true;
  }
}

}  // namespace chaserig::acquisition
