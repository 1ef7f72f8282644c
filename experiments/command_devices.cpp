// `chaserig devices`: the built-in device schemes with their options and the devices each finds
// now, then every USB device present with the driver that could record from it.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/registry.hpp"
#include "acquisition/usb/usb_devices.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {
namespace {

namespace acq = acquisition;

std::string class_names(const std::vector<int>& classes) {
  std::string out;
  for (int c : classes) {
    const char* name = c == 1      ? "audio"
                       : c == 3    ? "HID"
                       : c == 8    ? "storage"
                       : c == 14   ? "video"
                       : c == 0xe0 ? "wireless"
                       : c == 0xff ? "vendor"
                                   : nullptr;
    if (!out.empty()) out += ',';
    out += name ? std::string(name) : std::to_string(c);
  }
  return out.empty() ? "-" : out;
}

void list_usb(const std::vector<acq::FoundDevice>& found) {
  const auto usb = acq::usb::list_usb_devices();
  std::cout << "USB devices present:" << (usb.empty() ? " none that libusb can see\n" : "\n");
  for (const auto& u : usb) {
    const std::string id = acq::usb::vid_pid_text(u.vid, u.pid);
    std::cout << "  " << id << "  " << (u.manufacturer.empty() ? "?" : u.manufacturer) << " / "
              << (u.product.empty() ? "?" : u.product)
              << (u.serial.empty() ? "" : "  serial " + u.serial) << "  bus " << u.bus
              << " address " << u.address << "  class " << class_names(u.interface_classes);
    for (const auto& h : u.hidraw) std::cout << "  " << h;
    std::string driver;
    for (const auto& f : found) {
      if (f.usable && f.uri.find(id) != std::string::npos) driver = f.uri;
    }
    std::cout << "\n    recorded by: " << (driver.empty() ? "no driver of this build" : driver)
              << "\n";
    if (!u.access_problem.empty()) std::cout << "    no access: " << u.access_problem;
  }
}

}  // namespace

void add_devices_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "devices", "List device schemes, their options, the devices found, and USB devices present");
  cmd->callback([] {
    std::vector<acq::FoundDevice> all_found;
    for (const auto& s : acq::builtin_schemes()) {
      std::cout << s.scheme << ":  " << s.summary << "\n  example: " << s.example << "\n";
      for (const auto& o : s.options) {
        std::cout << "  " << acq::describe(o) << "\n";
      }
      const auto found = s.discover ? s.discover() : std::vector<acq::FoundDevice>{};
      std::cout << "  found:" << (found.empty() ? " none\n" : "\n");
      for (const auto& f : found) std::cout << "    " << f.uri << "  " << f.description << "\n";
      all_found.insert(all_found.end(), found.begin(), found.end());
      std::cout << "\n";
    }
    list_usb(all_found);
  });
}

}  // namespace chaserig::experiments
