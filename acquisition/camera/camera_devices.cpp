// Camera discovery from /dev and sysfs, and the holders of a device node from /proc.
#include "acquisition/camera/camera_devices.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace chaserig::acquisition::camera {
namespace fs = std::filesystem;

namespace {
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}
}  // namespace

std::vector<FoundDevice> discover_cameras() {
  std::vector<FoundDevice> found;
  std::error_code ec;
  std::vector<int> indices;
  for (const auto& e : fs::directory_iterator("/sys/class/video4linux", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("video", 0) == 0 && name.size() > 5 &&
        std::all_of(name.begin() + 5, name.end(), is_digit)) {
      indices.push_back(std::stoi(name.substr(5)));
    }
  }
  std::sort(indices.begin(), indices.end());
  for (const int i : indices) {
    const std::string node = "/dev/video" + std::to_string(i);
    const std::string product =
        first_line("/sys/class/video4linux/video" + std::to_string(i) + "/name");
    FoundDevice d;
    d.uri = "camera:" + std::to_string(i);
    d.description = (product.empty() ? std::string("V4L2 device") : product) + " (" + node + ")";
    if (::access(node.c_str(), R_OK | W_OK) != 0) {
      d.usable = false;
      d.description += ": no permission (add the user to the 'video' group)";
    }
    found.push_back(d);
  }
  return found;
}

std::pair<std::uint16_t, std::uint16_t> usb_ids_of(int index) {
  // device/ is the USB interface; its parent, the USB device, has the ids.
  const fs::path usb =
      fs::path("/sys/class/video4linux/video" + std::to_string(index)) / "device" / "..";
  const auto hex = [](const std::string& s) -> std::uint16_t {
    try {
      return static_cast<std::uint16_t>(std::stoul(s, nullptr, 16));
    } catch (const std::exception&) {
      return 0;
    }
  };
  return {hex(first_line(usb / "idVendor")), hex(first_line(usb / "idProduct"))};
}

std::string processes_holding(const std::string& node) {
  std::string out;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), is_digit)) continue;
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      if (fs::read_symlink(fd.path(), link_ec) == node) {
        out += (out.empty() ? "" : ", ") + pid + " (" + first_line(proc.path() / "comm") + ")";
        break;
      }
    }
  }
  return out;
}

}  // namespace chaserig::acquisition::camera
