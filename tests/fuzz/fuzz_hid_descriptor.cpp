// Fuzzes the HID report-descriptor parser and the pen/touch layout built from it: any bytes are
// parsed or refused with chaserig::InputError, never a crash, a hang or unbounded memory.
#include <array>
#include <cstdint>
#include <span>

#include "acquisition/hid/hid_descriptor.hpp"
#include "acquisition/hid/hid_report.hpp"
#include "fitting/core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace hid = chaserig::acquisition::hid;
  try {
    const hid::Descriptor d = hid::parse_descriptor(std::span(data, size));
    for (const auto& r : d.reports) (void)d.report_bytes(r.kind, r.report_id);
    for (auto app : {hid::Application::Pen, hid::Application::Touch}) {
      try {
        (void)hid::make_layout(d, {app, std::array<double, 2>{300.0, 200.0}});
      } catch (const chaserig::InputError&) {
      }
    }
  } catch (const chaserig::InputError&) {
  }
  return 0;
}
