// Writing the udev rule for one device, and telling a permission problem from other failures.
#include "acquisition/usb/udev_rule.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "acquisition/usb/usb_devices.hpp"

namespace chaserig::acquisition::usb {

std::string udev_rule_for(std::uint16_t vid, std::uint16_t pid) {
  const std::string v = vid_pid_text(vid, pid).substr(0, 4);
  const std::string p = vid_pid_text(vid, pid).substr(5);
  return "# /etc/udev/rules.d/70-chaserig.rules, then: sudo udevadm control --reload && "
         "sudo udevadm trigger\n"
         "SUBSYSTEM==\"hidraw\", ATTRS{idVendor}==\"" +
         v + "\", ATTRS{idProduct}==\"" + p +
         "\", TAG+=\"uaccess\"\n"
         "SUBSYSTEM==\"usb\", ATTR{idVendor}==\"" +
         v + "\", ATTR{idProduct}==\"" + p + "\", TAG+=\"uaccess\"\n";
}

std::string permission_problem(const std::string& node, std::uint16_t vid, std::uint16_t pid) {
  if (::access(node.c_str(), R_OK | W_OK) == 0) return {};
  const int err = errno;
  std::string why = node + ": " + std::strerror(err);
  if (err == EACCES || err == EPERM) {
    why += "; this rule grants the logged-in user access:\n" + udev_rule_for(vid, pid);
  }
  return why;
}

}  // namespace chaserig::acquisition::usb
