// A generic HID report-descriptor parser (pure: bytes -> fields): the layout of every input,
// output and feature report a device declares, with usages, ranges, units and collections.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chaserig::acquisition::hid {

// An extended usage: page in the high 16 bits, id in the low 16 (HID 1.11, 6.2.2.8).
using Usage = std::uint32_t;
constexpr Usage usage(std::uint16_t page, std::uint16_t id) {
  return (static_cast<Usage>(page) << 16) | id;
}
inline constexpr std::uint16_t kPageGenericDesktop = 0x01;
inline constexpr std::uint16_t kPageDigitizer = 0x0D;
inline constexpr Usage kUsageX = usage(kPageGenericDesktop, 0x30);
inline constexpr Usage kUsageY = usage(kPageGenericDesktop, 0x31);
inline constexpr Usage kUsagePen = usage(kPageDigitizer, 0x02);
inline constexpr Usage kUsageTouchScreen = usage(kPageDigitizer, 0x04);
inline constexpr Usage kUsageFinger = usage(kPageDigitizer, 0x22);
inline constexpr Usage kUsageTipPressure = usage(kPageDigitizer, 0x30);
inline constexpr Usage kUsageInRange = usage(kPageDigitizer, 0x32);
inline constexpr Usage kUsageXTilt = usage(kPageDigitizer, 0x3D);
inline constexpr Usage kUsageYTilt = usage(kPageDigitizer, 0x3E);
inline constexpr Usage kUsageTipSwitch = usage(kPageDigitizer, 0x42);
inline constexpr Usage kUsageConfidence = usage(kPageDigitizer, 0x47);
inline constexpr Usage kUsageContactId = usage(kPageDigitizer, 0x51);
inline constexpr Usage kUsageContactCount = usage(kPageDigitizer, 0x54);

enum class ReportKind : std::uint8_t { Input, Output, Feature };

struct Collection {
  std::uint8_t type = 0;  // 0 physical, 1 application, 2 logical, ...
  Usage usage = 0;        // 0 when the collection names none
  int parent = -1;        // index into Descriptor::collections, -1 at the top
};

// One value in a report: a variable item expands to one field per report count.
struct Field {
  ReportKind kind = ReportKind::Input;
  std::uint8_t report_id = 0;    // 0 when the device numbers no reports
  std::uint32_t bit_offset = 0;  // from the first bit after the report id byte
  std::uint32_t bit_size = 0;
  Usage usage = 0;  // 0 for padding and constants without a usage
  bool constant = false, variable = true, relative = false;
  std::int32_t logical_min = 0, logical_max = 0;
  std::int32_t physical_min = 0, physical_max = 0;  // as given; see physical_range()
  std::uint32_t unit = 0;                           // HID unit nibbles (system, length, ...)
  int unit_exponent = 0;
  int collection = -1;  // innermost enclosing collection
};

struct ReportSize {
  ReportKind kind;
  std::uint8_t report_id;
  std::uint32_t bits;
};

struct Descriptor {
  std::vector<Collection> collections;
  std::vector<Field> fields;
  std::vector<ReportSize> reports;  // payload bits of each report, report id byte excluded
  bool numbered = false;            // reports start with a report id byte
  // Bytes on the wire for a report: the payload rounded up, plus the id byte when numbered;
  // 0 for a report the descriptor does not declare.
  std::size_t report_bytes(ReportKind kind, std::uint8_t id) const;
  // True when collection `index` is `ancestor` or lies inside it.
  bool within(int index, int ancestor) const;
};

// Throws chaserig::InputError naming the byte offset and what is wrong for a malformed
// descriptor (item past the end, unbalanced collections or push/pop, report id 0, a report id
// after unnumbered items, inverted usage ranges, absurd sizes). Long items are skipped.
Descriptor parse_descriptor(std::span<const std::uint8_t> bytes);

// A field's physical range: the logical one when the descriptor gives both physical bounds 0.
inline std::int32_t physical_min(const Field& f) {
  return f.physical_min == 0 && f.physical_max == 0 ? f.logical_min : f.physical_min;
}
inline std::int32_t physical_max(const Field& f) {
  return f.physical_min == 0 && f.physical_max == 0 ? f.logical_max : f.physical_max;
}

}  // namespace chaserig::acquisition::hid
