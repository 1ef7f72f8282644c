// The USB devices plugged in now, as `chaserig devices` lists them: identity and strings (from
// sysfs, readable without permission), interface classes, hidraw nodes, and whether we may open it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace chaserig::acquisition::usb {

struct UsbDevice {
  std::uint16_t vid = 0, pid = 0;
  int bus = 0, address = 0;
  std::string manufacturer, product, serial;  // empty when the device gives none
  std::vector<int> interface_classes;         // bInterfaceClass: 3 HID, 14 video, ...
  std::vector<std::string> hidraw;            // /dev/hidrawN of its HID interfaces
  // What opening its nodes for reading and writing says: empty when allowed, else why not.
  std::string access_problem;
};

// Empty (not an error) when libusb cannot start, as in a container without /dev/bus/usb.
std::vector<UsbDevice> list_usb_devices();

// "056a:0383"
std::string vid_pid_text(std::uint16_t vid, std::uint16_t pid);

}  // namespace chaserig::acquisition::usb
