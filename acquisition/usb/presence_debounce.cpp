// The settling rule of PresenceDebounce.
#include "acquisition/usb/presence_debounce.hpp"

namespace chaserig::acquisition::usb {

void PresenceDebounce::observe(TimeNs now, bool present) {
  if (!present) {
    present_since_.reset();
  } else if (!present_since_) {
    present_since_ = now;
  }
}

bool PresenceDebounce::settled(TimeNs now) const {
  return present_since_ && now - *present_since_ >= settle_ns_;
}

}  // namespace chaserig::acquisition::usb
