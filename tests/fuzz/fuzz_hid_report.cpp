// Fuzzes the HID report parser: the input is a descriptor (two length bytes, little-endian, then
// the bytes) followed by reports (a length byte, then the bytes); every report decodes, or is
// counted as another application's or malformed, never read past its end.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>

#include "acquisition/hid/hid_descriptor.hpp"
#include "acquisition/hid/hid_report.hpp"
#include "fitting/core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace hid = chaserig::acquisition::hid;
  if (size < 2) return 0;
  const std::size_t dlen = std::min<std::size_t>(data[0] | (data[1] << 8), size - 2);
  std::optional<hid::ReportParser> parser;
  try {
    parser.emplace(hid::make_layout(hid::parse_descriptor(std::span(data + 2, dlen)),
                                    {std::nullopt, std::array<double, 2>{300.0, 200.0}}));
  } catch (const chaserig::InputError&) {
    return 0;
  }
  for (std::size_t i = 2 + dlen; i < size;) {
    const std::size_t n = std::min<std::size_t>(data[i], size - i - 1);
    hid::Reading r;
    if (parser->parse(std::span(data + i + 1, n), r) == hid::ReportResult::Reading && r.valid) {
      // Positions stay on the surface's scale (a value beyond the logical range is the device's).
      if (!std::isfinite(r.position_m[0]) || !std::isfinite(r.position_m[1])) std::abort();
    }
    i += 1 + n;
  }
  return 0;
}
