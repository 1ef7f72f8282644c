// The hidapi (hidraw) transport, with the report descriptor read by ioctl from the hidraw node
// (hidapi 0.13 has no call for it), and the recording transport that replays a raw capture.
#include "acquisition/hid/hid_transport.hpp"

#include <fcntl.h>
#include <hidapi.h>
#include <linux/hidraw.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "acquisition/usb/udev_rule.hpp"
#include "acquisition/usb/usb_devices.hpp"
#include "acquisition/usb/usb_presence.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::hid {
namespace {

std::string narrow(const wchar_t* w) {
  std::string out;
  for (; w && *w; ++w) out += *w < 128 ? static_cast<char>(*w) : '?';
  return out;
}

void init_hidapi() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (hid_init() != 0) throw DeviceError("hid: hidapi failed to initialise");
  });
}

std::vector<std::uint8_t> read_descriptor(const std::string& node) {
  const int fd = ::open(node.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw DeviceError("hid: cannot open " + node +
                      " for its report descriptor: " + std::strerror(errno) +
                      (errno == EACCES ? " (a udev rule granting the user access fixes it)" : ""));
  }
  int size = 0;
  hidraw_report_descriptor d{};
  const bool ok = ::ioctl(fd, HIDIOCGRDESCSIZE, &size) == 0 && size > 0 &&
                  size <= HID_MAX_DESCRIPTOR_SIZE &&
                  (d.size = static_cast<__u32>(size), ::ioctl(fd, HIDIOCGRDESC, &d) == 0);
  const int err = errno;
  ::close(fd);
  if (!ok)
    throw DeviceError("hid: " + node +
                      ": reading the report descriptor failed: " + std::strerror(err));
  return {d.value, d.value + size};
}

class HidapiTransport final : public Transport {
 public:
  HidapiTransport(HidapiTarget target, Clock& clock) : target_(std::move(target)), clock_(clock) {}
  ~HidapiTransport() override { close(); }

  DeviceIdentity open(TimeNs) override {
    init_hidapi();
    close();
    DeviceIdentity id;
    const std::string path = target_.path.empty() ? find_path(id) : identify_path(id);
    dev_ = hid_open_path(path.c_str());
    if (!dev_) {
      const std::string denied = usb::permission_problem(path, id.vid, id.pid);
      throw DeviceError("hid: cannot open " + (id.name.empty() ? path : id.name + " at " + path) +
                        ": " + (denied.empty() ? narrow(hid_error(nullptr)) : denied));
    }
    id.descriptor = read_descriptor(path);
    id.phys = path;
    if (id.name.empty()) {
      wchar_t buf[256] = {};
      if (hid_get_product_string(dev_, buf, 255) == 0) id.name = narrow(buf);
    }
    return id;
  }

  ReadStatus read(ArrivedReport& out, TimeNs timeout_ns) override {
    if (!dev_) {
      error_ = "device not open";
      return ReadStatus::Error;
    }
    out.bytes.resize(4096);
    const int ms = static_cast<int>(std::max<TimeNs>(timeout_ns / 1'000'000, 0));
    const int n = hid_read_timeout(dev_, out.bytes.data(), out.bytes.size(), ms);
    out.arrival_ns = clock_.now();  // stamped on arrival, on the acquisition thread
    if (n < 0) {
      error_ = "hid: read failed: " + narrow(hid_error(dev_)) + " (device unplugged?)";
      return ReadStatus::Error;
    }
    if (n == 0) return ReadStatus::Timeout;
    out.bytes.resize(static_cast<std::size_t>(n));
    return ReadStatus::Ok;
  }

  void close() override {
    if (dev_) hid_close(dev_);
    dev_ = nullptr;
  }
  std::string error() const override { return error_; }
  bool live() const override { return true; }

  DeviceReturn await_return(TimeNs timeout_ns) override {
    if (!presence_) {
      // The look is the HID enumeration itself (serial included, and buses libusb does not see);
      // libusb's hotplug events only make it prompt.
      presence_ = std::make_unique<usb::UsbPresence>(target_.vid, target_.pid, [this] {
        if (!target_.path.empty()) return std::filesystem::exists(target_.path);
        DeviceIdentity unused;
        try {
          find_path(unused);
          return true;
        } catch (const DeviceError&) {
          return false;
        }
      });
    }
    return presence_->await(timeout_ns) ? DeviceReturn::Back : DeviceReturn::Absent;
  }

 private:
  // A hidraw node given by path: its identity as the enumeration knows it (for messages).
  std::string identify_path(DeviceIdentity& id) const {
    hid_device_info* all = hid_enumerate(0, 0);
    for (hid_device_info* d = all; d; d = d->next) {
      if (target_.path != d->path) continue;
      id.name = narrow(d->product_string);
      id.vid = d->vendor_id;
      id.pid = d->product_id;
      id.bus = static_cast<std::uint32_t>(d->bus_type);
      break;
    }
    hid_free_enumeration(all);
    return target_.path;
  }

  // The interface of vid:pid (and serial) whose top-level usage is the wanted digitizer.
  std::string find_path(DeviceIdentity& id) const {
    hid_device_info* all = hid_enumerate(target_.vid, target_.pid);
    std::string best, any;
    int best_rank = 0;
    for (hid_device_info* d = all; d; d = d->next) {
      if (!target_.serial.empty() && narrow(d->serial_number) != target_.serial) continue;
      if (any.empty()) any = d->path;
      const int want = target_.prefer_touch ? 0x04 : 0x02;
      const int rank = d->usage_page == 0x0D ? (d->usage == want ? 2 : 1) : 0;
      if (rank > best_rank || best.empty()) {
        best_rank = rank;
        best = d->path;
        id.name = narrow(d->product_string);
        id.vid = d->vendor_id;
        id.pid = d->product_id;
        id.bus = static_cast<std::uint32_t>(d->bus_type);
      }
    }
    hid_free_enumeration(all);
    if (best.empty()) {
      throw DeviceError("hid: no HID device " + usb::vid_pid_text(target_.vid, target_.pid) +
                        (target_.serial.empty() ? "" : " with serial " + target_.serial) +
                        " is plugged in (chaserig devices lists those that are)");
    }
    return best;
  }

  HidapiTarget target_;
  Clock& clock_;
  hid_device* dev_ = nullptr;
  std::string error_;
  std::unique_ptr<usb::UsbPresence> presence_;  // made when the device first leaves
};

class RecordingTransport final : public Transport {
 public:
  RecordingTransport(Recording recording, Clock& clock)
      : recording_(std::move(recording)), clock_(clock) {}

  DeviceIdentity open(TimeNs origin_ns) override {
    if (next_ == 0) origin_ns_ = origin_ns;  // a reopen goes on where the stream was
    return recording_.device;
  }

  ReadStatus read(ArrivedReport& out, TimeNs timeout_ns) override {
    if (next_ >= recording_.reports.size()) return ReadStatus::EndOfStream;
    const RecordedReport& r = recording_.reports[next_];
    const TimeNs t = origin_ns_ + r.time_us * 1000;
    const TimeNs now = clock_.now();
    if (t > now + timeout_ns) {
      clock_.sleep_until(now + timeout_ns);
      return ReadStatus::Timeout;
    }
    clock_.sleep_until(t);
    out.arrival_ns = t;
    out.bytes = r.bytes;
    ++next_;
    return ReadStatus::Ok;
  }

  void close() override {}
  std::string error() const override { return {}; }
  bool live() const override { return false; }

 private:
  Recording recording_;
  Clock& clock_;
  TimeNs origin_ns_ = 0;
  std::size_t next_ = 0;
};

}  // namespace

std::unique_ptr<Transport> hidapi_transport(const HidapiTarget& target, Clock& clock) {
  return std::make_unique<HidapiTransport>(target, clock);
}

std::vector<FoundDevice> discover_hidapi() {
  std::vector<FoundDevice> out;
  try {
    init_hidapi();
  } catch (const DeviceError&) {
    return out;
  }
  hid_device_info* all = hid_enumerate(0, 0);
  for (hid_device_info* d = all; d; d = d->next) {
    // hidraw lists each interface once per top-level collection: one line per node is enough.
    // Appended piece by piece: GCC 12 at -O3 sees a false overlap in "literal" + temporary.
    std::string uri = "hid:";
    uri += usb::vid_pid_text(d->vendor_id, d->product_id);
    if (const std::string serial = narrow(d->serial_number); !serial.empty()) {
      uri += ':';
      uri += serial;
    }
    const bool digitizer = d->usage_page == 0x0D && (d->usage == 0x02 || d->usage == 0x04);
    FoundDevice f{
        uri, narrow(d->manufacturer_string) + " " + narrow(d->product_string) + " at " + d->path,
        digitizer};
    if (digitizer) {
      f.description += d->usage == 0x02 ? " (pen)" : " (touch screen)";
      if (auto denied = usb::permission_problem(d->path, d->vendor_id, d->product_id);
          !denied.empty()) {
        f.description += ": cannot be opened: " + denied;
      }
    } else {
      f.description += ": not a pen or touch screen (no digitizer position)";
    }
    const bool seen = std::any_of(out.begin(), out.end(), [&](const FoundDevice& o) {
      return o.description == f.description;
    });
    if (!seen) out.push_back(std::move(f));
  }
  hid_free_enumeration(all);
  return out;
}

std::unique_ptr<Transport> recording_transport(Recording recording, Clock& clock) {
  return std::make_unique<RecordingTransport>(std::move(recording), clock);
}

}  // namespace chaserig::acquisition::hid
