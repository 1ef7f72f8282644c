// Waiting for a USB device that left to come back: libusb hotplug events where the platform has
// them (else polling), each a hint that triggers a look, debounced by PresenceDebounce.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition::usb {

class UsbPresence {
 public:
  // Watches vid:pid. `is_present` is the look (a driver's own, such as its HID enumeration with
  // the serial); by default, whether libusb lists a device with that vid:pid.
  UsbPresence(std::uint16_t vid, std::uint16_t pid, std::function<bool()> is_present = {});
  ~UsbPresence();
  UsbPresence(const UsbPresence&) = delete;
  UsbPresence& operator=(const UsbPresence&) = delete;

  // Waits up to `timeout_ns` of wall time for the device to be present and settled.
  bool await(TimeNs timeout_ns);
  bool has_hotplug() const;  // false: the platform gives no events, so looks are polled

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chaserig::acquisition::usb
