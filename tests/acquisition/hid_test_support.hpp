// Helpers for the HID tests: the real descriptors read in place from ../shared/data/real/hid,
// and reports encoded from known values through a parsed layout (the inverse of the parser).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "acquisition/hid/hid_report.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition::hid::testing {

// The descriptor bytes of a file in real/hid (their sources are in its README).
inline std::vector<std::uint8_t> real_descriptor(const std::string& name) {
  const auto j = read_json_file(std::string(CHASERIG_SHARED_DATA) + "/real/hid/" + name + ".json");
  std::vector<std::uint8_t> out;
  const std::string hex = j.at("rdesc").get<std::string>();
  for (std::size_t i = 0; i + 1 < hex.size(); i += 3) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

inline void put(std::vector<std::uint8_t>& report, bool numbered, const FieldRef& f,
                std::int64_t value) {
  ASSERT_TRUE(f.present);
  const std::size_t base = numbered ? 1 : 0;
  const std::uint64_t bits =
      static_cast<std::uint64_t>(value) & (f.bit_size >= 64 ? ~0ull : (1ull << f.bit_size) - 1);
  for (std::uint32_t b = 0; b < f.bit_size; ++b) {
    const std::uint32_t at = f.bit_offset + b;
    auto& byte = report[base + at / 8];
    const auto mask = static_cast<std::uint8_t>(1u << (at % 8));
    byte = static_cast<std::uint8_t>(((bits >> b) & 1u) ? (byte | mask) : (byte & ~mask));
  }
}

inline std::vector<std::uint8_t> empty_report(const Layout& layout, const ReportLayout& r) {
  std::vector<std::uint8_t> out(r.bytes, 0);
  if (layout.numbered) out[0] = r.report_id;
  return out;
}

// Logical X and Y of a position in the capture frame (metres), inverse of the frame rule.
inline std::int64_t logical_x(const FieldRef& f, double x_m, double width_m) {
  return f.logical_min + std::llround(x_m / width_m * (f.logical_max - f.logical_min));
}
inline std::int64_t logical_y(const FieldRef& f, double y_m, double height_m) {
  return f.logical_max - std::llround(y_m / height_m * (f.logical_max - f.logical_min));
}

struct Contact {
  std::int64_t id;
  bool down;
  double x_m, y_m;
};

// A touch report with `contacts` in its first slots and the contact count set.
inline std::vector<std::uint8_t> touch_report(const Layout& layout,
                                              const std::vector<Contact>& contacts) {
  const ReportLayout& r = layout.reports.front();
  auto rep = empty_report(layout, r);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const ContactSlot& s = r.slots[i];
    const Contact& c = contacts[i];
    put(rep, layout.numbered, s.tip, c.down ? 1 : 0);
    if (s.confidence.present) put(rep, layout.numbered, s.confidence, 1);
    if (s.in_range.present) put(rep, layout.numbered, s.in_range, c.down ? 1 : 0);
    put(rep, layout.numbered, s.contact_id, c.id);
    put(rep, layout.numbered, s.x, logical_x(s.x, c.x_m, layout.surface_m[0]));
    put(rep, layout.numbered, s.y, logical_y(s.y, c.y_m, layout.surface_m[1]));
  }
  if (r.contact_count.present) {
    put(rep, layout.numbered, r.contact_count, static_cast<std::int64_t>(contacts.size()));
  }
  return rep;
}

}  // namespace chaserig::acquisition::hid::testing
