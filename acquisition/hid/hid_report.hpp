// The report parser: from a parsed descriptor, the layout of a pen or touch-screen application,
// and each input report turned into one fingertip reading in the surface's frame (metres).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "acquisition/hid/hid_descriptor.hpp"

namespace chaserig::acquisition::hid {

enum class Application { Pen, Touch };

struct LayoutOptions {
  std::optional<Application> application;           // nullopt: the pen if present, else touch
  std::optional<std::array<double, 2>> surface_mm;  // overrides the descriptor's extents
};

// The value of one field in reports of one id; `present` false when the report lacks it.
struct FieldRef {
  bool present = false;
  std::uint32_t bit_offset = 0, bit_size = 0;
  bool is_signed = false;
  std::int32_t logical_min = 0, logical_max = 0;
};

// value = offset + scale * logical: a field in physical units (degrees for tilt).
struct LinearMap {
  double offset = 0.0, scale = 1.0;
  double at(std::int64_t logical) const { return offset + scale * static_cast<double>(logical); }
};

struct ContactSlot {
  FieldRef tip, in_range, confidence, contact_id, x, y, pressure;
};

// One input report id of the chosen application: a pen, or a touch screen's contact slots.
struct ReportLayout {
  std::uint8_t report_id = 0;
  std::size_t bytes = 0;           // on the wire, id byte included when numbered
  std::vector<ContactSlot> slots;  // a pen has one
  FieldRef tilt_x, tilt_y, contact_count;
  LinearMap tilt_x_map, tilt_y_map;  // to degrees, or the logical value when no angle unit
};

struct Layout {
  Application application = Application::Pen;
  bool numbered = false;
  std::vector<ReportLayout> reports;
  // Reports the device declares for other applications (a vendor channel, a mouse): skipped
  // silently; any other id, or a wrong length, is malformed.
  std::vector<std::pair<std::uint8_t, std::size_t>> other_reports;
  std::array<double, 2> surface_m{};  // width (along HID X) and height (along HID Y)
  std::vector<std::string> warnings;  // e.g. surface_mm overriding the descriptor's units
  bool has_pressure = false;
  bool has_tilt = false;         // X and Y tilt in a pen report
  bool tilt_in_degrees = false;  // both with an angle unit; otherwise logical units
};

// Throws chaserig::InputError: no absolute X/Y (a mouse: says so), no digitizer application,
// the asked-for application missing, or no usable physical size without surface_mm.
Layout make_layout(const Descriptor& d, const LayoutOptions& options);

// What one report says, in the capture frame: origin at the corner of logical minimum X and
// maximum Y (HID Y runs down the surface, ours up), x along HID X, y = Ymax - Y, z = 0.
struct Reading {
  bool valid = false;  // a pen in range, or the tracked contact touching
  std::array<double, 3> position_m{};
  std::optional<double> pressure;  // 0-1 of the logical range
  bool tip = false, in_range = false;
  std::optional<std::array<double, 2>> tilt;  // degrees (Layout::tilt_in_degrees) or logical
  std::optional<std::uint32_t> contact_id;
  std::optional<std::uint32_t> contact_count;
};

enum class ReportResult {
  Reading,     // `out` holds this report's reading
  Other,       // a report of another application: nothing to say
  UnknownId,   // malformed: an id the descriptor does not declare
  WrongLength  // malformed: not the length the descriptor declares for its id
};

// Stateful for a touch screen: it tracks the contact that touched first and is still down; when
// that one lifts, readings are invalid until a contact touches again, which is tracked next.
class ReportParser {
 public:
  explicit ReportParser(Layout layout);
  const Layout& layout() const { return layout_; }
  ReportResult parse(std::span<const std::uint8_t> report, Reading& out);

 private:
  Reading pen(const ReportLayout& r, std::span<const std::uint8_t> payload) const;
  Reading touch(const ReportLayout& r, std::span<const std::uint8_t> payload);
  std::array<double, 3> position(const ContactSlot& s, std::span<const std::uint8_t> p) const;

  Layout layout_;
  std::optional<std::uint32_t> tracked_;  // the contact id being followed
  // Contacts down in the previous report: only a contact that touches anew may be tracked.
  std::vector<std::uint32_t> down_before_, down_now_;
};

// The field's value, sign-extended when its logical minimum is negative. The span must hold it.
std::int64_t field_value(const FieldRef& f, std::span<const std::uint8_t> payload);

}  // namespace chaserig::acquisition::hid
