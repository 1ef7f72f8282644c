// Listing USB devices: libusb for what is on the bus and its descriptors, sysfs for the strings
// (libusb would have to open the device) and for which hidraw nodes belong to which device.
#include "acquisition/usb/usb_devices.hpp"

#include <libusb.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "acquisition/usb/udev_rule.hpp"

namespace chaserig::acquisition::usb {
namespace {

namespace fs = std::filesystem;

std::string sysfs_text(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

// The sysfs name of a device: "BUS-PORT.PORT...", or "usbBUS" for a root hub.
std::string sysfs_name(libusb_device* dev) {
  std::uint8_t ports[8];
  const int n = libusb_get_port_numbers(dev, ports, sizeof ports);
  const int bus = libusb_get_bus_number(dev);
  if (n <= 0) return "usb" + std::to_string(bus);
  std::string name = std::to_string(bus) + "-";
  for (int i = 0; i < n; ++i) {
    if (i > 0) name += '.';
    name += std::to_string(ports[i]);
  }
  return name;
}

// hidraw nodes whose USB device (the parent of their interface) is `device_dir`.
std::vector<std::string> hidraw_nodes_of(const fs::path& device_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path want = fs::canonical(device_dir, ec);
  if (ec) return out;
  for (const auto& e : fs::directory_iterator("/sys/class/hidraw", ec)) {
    // .../B-P/B-P:C.I/0003:VVVV:PPPP.NNNN/hidraw/hidrawN -> device is the HID device directory.
    const fs::path hid_dev = fs::canonical(e.path() / "device", ec);
    if (ec) continue;
    if (hid_dev.parent_path().parent_path() == want) {
      out.push_back("/dev/" + e.path().filename().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> interface_classes_of(libusb_device* dev) {
  std::vector<int> out;
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(dev, &config) != 0 || !config) return out;
  for (int i = 0; i < config->bNumInterfaces; ++i) {
    const libusb_interface& itf = config->interface[i];
    if (itf.num_altsetting > 0) {
      const int c = itf.altsetting[0].bInterfaceClass;
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
  }
  libusb_free_config_descriptor(config);
  return out;
}

}  // namespace

std::string vid_pid_text(std::uint16_t vid, std::uint16_t pid) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x:%04x", vid, pid);
  return buf;
}

std::vector<UsbDevice> list_usb_devices() {
  std::vector<UsbDevice> out;
  libusb_context* ctx = nullptr;
  if (libusb_init(&ctx) != 0) return out;
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    if (d.bDeviceClass == LIBUSB_CLASS_HUB) continue;  // hubs are not what a lab plugs in
    UsbDevice u;
    u.vid = d.idVendor;
    u.pid = d.idProduct;
    u.bus = libusb_get_bus_number(list[i]);
    u.address = libusb_get_device_address(list[i]);
    const fs::path dir = fs::path("/sys/bus/usb/devices") / sysfs_name(list[i]);
    u.manufacturer = sysfs_text(dir / "manufacturer");
    u.product = sysfs_text(dir / "product");
    u.serial = sysfs_text(dir / "serial");
    u.interface_classes = interface_classes_of(list[i]);
    u.hidraw = hidraw_nodes_of(dir);
    char node[32];
    std::snprintf(node, sizeof node, "/dev/bus/usb/%03d/%03d", u.bus, u.address);
    u.access_problem = permission_problem(node, u.vid, u.pid);
    for (const auto& h : u.hidraw) {
      if (u.access_problem.empty()) u.access_problem = permission_problem(h, u.vid, u.pid);
    }
    out.push_back(std::move(u));
  }
  if (n >= 0) libusb_free_device_list(list, 1);
  libusb_exit(ctx);
  std::sort(out.begin(), out.end(), [](const UsbDevice& a, const UsbDevice& b) {
    return std::tie(a.bus, a.address) < std::tie(b.bus, b.address);
  });
  return out;
}

}  // namespace chaserig::acquisition::usb
