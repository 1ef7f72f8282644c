// The cameras Linux has (/dev/video*, named from sysfs) and which processes hold one open, for
// `chaserig devices` and for the message when a camera is busy.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition::camera {

std::vector<FoundDevice> discover_cameras();
// The USB vid:pid of /dev/videoN from sysfs, or 0:0 for a camera not on USB.
std::pair<std::uint16_t, std::uint16_t> usb_ids_of(int index);
// "PID (name), PID (name)" of every process with `node` open, as /proc shows it (empty if none
// or if /proc does not say).
std::string processes_holding(const std::string& node);

}  // namespace chaserig::acquisition::camera
