// UsbPresence over libusb: a context of its own, a hotplug callback that only raises a flag, and
// looks at least every second (hotplug) or every quarter second (polling), faster while settling.
#include "acquisition/usb/usb_presence.hpp"

#include <libusb.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "acquisition/usb/presence_debounce.hpp"

namespace chaserig::acquisition::usb {
namespace {

TimeNs wall_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool listed_in(libusb_context* ctx, std::uint16_t vid, std::uint16_t pid) {
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  bool found = false;
  for (ssize_t i = 0; i < n && !found; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) == 0) {
      found = d.idVendor == vid && d.idProduct == pid;
    }
  }
  if (n >= 0) libusb_free_device_list(list, 1);
  return found;
}

}  // namespace

struct UsbPresence::Impl {
  std::uint16_t vid, pid;
  std::function<bool()> is_present;
  libusb_context* ctx = nullptr;
  libusb_hotplug_callback_handle handle{};
  bool hotplug = false;
  bool hint = true;  // look at once on the first wait
  TimeNs last_look = 0;
  PresenceDebounce debounce;

  static int LIBUSB_CALL on_event(libusb_context*, libusb_device*, libusb_hotplug_event,
                                  void* self) {
    static_cast<Impl*>(self)->hint = true;
    return 0;  // stay registered
  }

  bool look() {
    if (is_present) return is_present();
    return ctx && listed_in(ctx, vid, pid);
  }
};

UsbPresence::UsbPresence(std::uint16_t vid, std::uint16_t pid, std::function<bool()> is_present)
    : impl_(std::make_unique<Impl>()) {
  impl_->vid = vid;
  impl_->pid = pid;
  impl_->is_present = std::move(is_present);
  if (libusb_init(&impl_->ctx) != 0) {
    impl_->ctx = nullptr;  // no libusb: looks only (polling), through is_present if given
    return;
  }
  if (libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) {
    impl_->hotplug = libusb_hotplug_register_callback(
                         impl_->ctx,
                         static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                                           LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
                         LIBUSB_HOTPLUG_NO_FLAGS, vid, pid, LIBUSB_HOTPLUG_MATCH_ANY,
                         &Impl::on_event, impl_.get(), &impl_->handle) == LIBUSB_SUCCESS;
  }
}

UsbPresence::~UsbPresence() {
  if (!impl_->ctx) return;
  if (impl_->hotplug) libusb_hotplug_deregister_callback(impl_->ctx, impl_->handle);
  libusb_exit(impl_->ctx);
}

bool UsbPresence::has_hotplug() const { return impl_->hotplug; }

bool UsbPresence::await(TimeNs timeout_ns) {
  Impl& s = *impl_;
  const TimeNs deadline = wall_now() + timeout_ns;
  for (;;) {
    const TimeNs now = wall_now();
    const TimeNs interval = s.debounce.settling(now) ? 50'000'000
                            : s.hotplug              ? 1'000'000'000
                                                     : 250'000'000;
    if (s.hint || now - s.last_look >= interval) {
      s.hint = false;
      s.last_look = now;
      s.debounce.observe(now, s.look());
    }
    if (s.debounce.settled(now)) return true;
    if (now >= deadline) return false;
    const TimeNs wait = std::min({deadline - now, interval, TimeNs{50'000'000}});
    if (s.hotplug) {
      timeval tv{0, static_cast<suseconds_t>(wait / 1000)};
      libusb_handle_events_timeout_completed(s.ctx, &tv, nullptr);
    } else {
      std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
    }
  }
}

}  // namespace chaserig::acquisition::usb
