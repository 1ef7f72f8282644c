// The cameras Linux has (/dev/video*, named from sysfs) and which processes hold one open, for
// `chaserig devices` and for the message when a camera is busy.
#pragma once

#include <string>
#include <vector>

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition::camera {

std::vector<FoundDevice> discover_cameras();
// "PID (name), PID (name)" of every process with `node` open, as /proc shows it (empty if none
// or if /proc does not say).
std::string processes_holding(const std::string& node);

}  // namespace chaserig::acquisition::camera
