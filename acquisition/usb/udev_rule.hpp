// The udev rule that lets the logged-in user open a device (hidraw and USB nodes, by vid:pid),
// printed when a device is present but its node refuses us; 70-chaserig.rules ships with it.
#pragma once

#include <cstdint>
#include <string>

namespace chaserig::acquisition::usb {

// The rule lines for vid:pid, and where to put them.
std::string udev_rule_for(std::uint16_t vid, std::uint16_t pid);

// A node we cannot open for reading and writing, with the rule that fixes it (named, ready to
// print), or empty when the node opens.
std::string permission_problem(const std::string& node, std::uint16_t vid, std::uint16_t pid);

}  // namespace chaserig::acquisition::usb
