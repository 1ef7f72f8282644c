// When a device that left counts as back: present at every look for a settling time. Hotplug
// events are only hints that trigger a look, so duplicate or missing events change nothing.
#pragma once

#include <optional>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition::usb {

class PresenceDebounce {
 public:
  // A device re-enumerates and its hidraw node appears in stages: 300 ms covers both.
  explicit PresenceDebounce(TimeNs settle_ns = 300'000'000) : settle_ns_(settle_ns) {}

  // One look at whether the device is there, at rig time `now`.
  void observe(TimeNs now, bool present);
  // Seen present at every look for at least the settling time.
  bool settled(TimeNs now) const;
  // Present but not yet settled: the caller should look again soon.
  bool settling(TimeNs now) const { return present_since_ && !settled(now); }

 private:
  TimeNs settle_ns_;
  std::optional<TimeNs> present_since_;
};

}  // namespace chaserig::acquisition::usb
