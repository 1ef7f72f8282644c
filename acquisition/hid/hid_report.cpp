// The pen or touch-screen layout found in a descriptor (usages, slots, the surface's size in
// metres) and the per-report decoding, with the touch screen's one-tracked-contact rule.
#include "acquisition/hid/hid_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::hid {
namespace {

FieldRef ref_of(const Field& f) {
  FieldRef r;
  r.present = true;
  r.bit_offset = f.bit_offset;
  r.bit_size = std::min<std::uint32_t>(f.bit_size, 32);
  r.is_signed = f.logical_min < 0;
  r.logical_min = f.logical_min;
  r.logical_max = f.logical_max;
  return r;
}

bool absolute_position(const Field& f) {
  return !f.constant && f.variable && !f.relative && f.kind == ReportKind::Input &&
         (f.usage == kUsageX || f.usage == kUsageY);
}

// Sets the slot member for a field's usage, first one wins (a repeated usage is not ours).
void assign(ContactSlot& s, const Field& f) {
  FieldRef* target = nullptr;
  switch (f.usage) {
    case kUsageX:
      target = &s.x;
      break;
    case kUsageY:
      target = &s.y;
      break;
    case kUsageTipSwitch:
      target = &s.tip;
      break;
    case kUsageInRange:
      target = &s.in_range;
      break;
    case kUsageConfidence:
      target = &s.confidence;
      break;
    case kUsageContactId:
      target = &s.contact_id;
      break;
    case kUsageTipPressure:
      target = &s.pressure;
      break;
    default:
      return;
  }
  if (!target->present) *target = ref_of(f);
}

const char* name_of(Application a) { return a == Application::Pen ? "pen" : "touch"; }

// Metres per physical unit, or nullopt for a unit that is not a plain length (HID 1.11, 6.2.2.7:
// nibble 0 the system, 1 SI linear (cm) or 3 English linear (inch); nibble 1 the length power).
std::optional<double> metres_per_unit(const Field& f) {
  const std::uint32_t system = f.unit & 0xFu;
  if ((f.unit & ~0xFFu) != 0 || ((f.unit >> 4) & 0xFu) != 1) return std::nullopt;
  const double base = system == 1 ? 0.01 : system == 3 ? 0.0254 : 0.0;
  if (base == 0.0) return std::nullopt;
  return base * std::pow(10.0, f.unit_exponent);
}

// Degrees per physical unit for an angle (nibble 0: 2 SI rotation, radians; 4 English rotation,
// degrees; nibble 1 the power, 1), or nullopt.
std::optional<double> degrees_per_unit(const Field& f) {
  const std::uint32_t system = f.unit & 0xFu;
  if ((f.unit & ~0xFFu) != 0 || ((f.unit >> 4) & 0xFu) != 1) return std::nullopt;
  const double base = system == 2 ? 180.0 / std::numbers::pi : system == 4 ? 1.0 : 0.0;
  if (base == 0.0) return std::nullopt;
  return base * std::pow(10.0, f.unit_exponent);
}

// A tilt field to degrees through its physical range and unit; nullopt without an angle unit.
std::optional<LinearMap> degrees_map(const Field& f) {
  const auto unit = degrees_per_unit(f);
  if (!unit || f.logical_max <= f.logical_min) return std::nullopt;
  const double per_logical = (static_cast<double>(physical_max(f)) - physical_min(f)) /
                             (static_cast<double>(f.logical_max) - f.logical_min);
  return LinearMap{(physical_min(f) - per_logical * f.logical_min) * *unit, per_logical * *unit};
}

std::optional<double> extent_m(const Field& f) {
  const auto scale = metres_per_unit(f);
  const double span = static_cast<double>(physical_max(f)) - physical_min(f);
  if (!scale || !(span > 0.0)) return std::nullopt;
  const double m = span * *scale;
  // Nothing a subject reaches across is under a centimetre or over ten metres.
  if (m < 0.01 || m > 10.0) return std::nullopt;
  return m;
}

}  // namespace

Layout make_layout(const Descriptor& d, const LayoutOptions& options) {
  const bool any_absolute = std::any_of(d.fields.begin(), d.fields.end(), absolute_position);
  if (!any_absolute) {
    const bool relative = std::any_of(d.fields.begin(), d.fields.end(), [](const Field& f) {
      return f.relative && (f.usage == kUsageX || f.usage == kUsageY);
    });
    throw InputError(std::string("HID device has no absolute position usages (X/Y ") +
                     (relative ? "are relative: a mouse" : "absent") +
                     "); a chasing rig needs a pen tablet or touch screen reporting absolute "
                     "X and Y");
  }
  std::vector<int> pens, touches;
  for (std::size_t i = 0; i < d.collections.size(); ++i) {
    const Collection& c = d.collections[i];
    if (c.type != 1) continue;
    if (c.usage == kUsagePen) pens.push_back(static_cast<int>(i));
    if (c.usage == kUsageTouchScreen) touches.push_back(static_cast<int>(i));
  }
  if (pens.empty() && touches.empty()) {
    throw InputError(
        "HID device has absolute X/Y but no Digitizer Pen (0x0D:0x02) or Touch Screen (0x0D:0x04) "
        "application; only pen tablets and touch screens are supported");
  }
  Layout out;
  out.numbered = d.numbered;
  out.application =
      options.application.value_or(pens.empty() ? Application::Touch : Application::Pen);
  const std::vector<int>& apps = out.application == Application::Pen ? pens : touches;
  if (apps.empty()) {
    throw InputError(std::string("HID device has no ") + name_of(out.application) +
                     " application (usage=" + name_of(out.application) + "); it has " +
                     (pens.empty() ? "touch" : "pen"));
  }
  auto in_app = [&](const Field& f) {
    return std::any_of(apps.begin(), apps.end(), [&](int a) { return d.within(f.collection, a); });
  };
  const Field* first_x = nullptr;
  const Field* first_y = nullptr;
  bool tilt_x_deg = true, tilt_y_deg = true;  // every tilt field seen has an angle unit
  for (const auto& report : d.reports) {
    if (report.kind != ReportKind::Input) continue;
    ReportLayout r;
    r.report_id = report.report_id;
    r.bytes = d.report_bytes(ReportKind::Input, report.report_id);
    std::vector<int> slot_collection;  // the logical collection each slot came from
    for (const Field& f : d.fields) {
      if (f.kind != ReportKind::Input || f.report_id != report.report_id || f.constant) continue;
      if (!in_app(f) || !f.variable || f.usage == 0) continue;
      if (f.usage == kUsageContactCount) {
        if (!r.contact_count.present) r.contact_count = ref_of(f);
        continue;
      }
      for (auto [u, ref, map, deg] :
           {std::tuple{kUsageXTilt, &r.tilt_x, &r.tilt_x_map, &tilt_x_deg},
            std::tuple{kUsageYTilt, &r.tilt_y, &r.tilt_y_map, &tilt_y_deg}}) {
        if (f.usage != u || ref->present) continue;
        *ref = ref_of(f);
        const auto m = degrees_map(f);
        *map = m.value_or(LinearMap{});
        *deg = *deg && m.has_value();
      }
      // A touch screen's contacts are its logical collections (Finger, named or not); a pen
      // has one slot however its collections nest.
      int key = 0;
      if (out.application == Application::Touch) {
        key = f.collection;
        while (key >= 0 && d.collections[static_cast<std::size_t>(key)].type != 2) {
          key = d.collections[static_cast<std::size_t>(key)].parent;
        }
      }
      auto it = std::find(slot_collection.begin(), slot_collection.end(), key);
      if (it == slot_collection.end()) {
        slot_collection.push_back(key);
        r.slots.emplace_back();
        it = slot_collection.end() - 1;
      }
      ContactSlot& s = r.slots[static_cast<std::size_t>(it - slot_collection.begin())];
      const bool had_x = s.x.present, had_y = s.y.present;
      assign(s, f);
      if (!had_x && s.x.present && !first_x) first_x = &f;
      if (!had_y && s.y.present && !first_y) first_y = &f;
    }
    // A slot needs X and Y with a real range to say where the finger is.
    std::erase_if(r.slots, [](const ContactSlot& s) {
      return !s.x.present || !s.y.present || s.x.logical_max <= s.x.logical_min ||
             s.y.logical_max <= s.y.logical_min;
    });
    if (r.slots.empty()) {
      out.other_reports.emplace_back(report.report_id, r.bytes);
      continue;
    }
    for (const auto& s : r.slots) out.has_pressure = out.has_pressure || s.pressure.present;
    if (out.application == Application::Pen) {
      out.has_tilt = out.has_tilt || (r.tilt_x.present && r.tilt_y.present);
    }
    out.reports.push_back(std::move(r));
  }
  if (out.reports.empty() || !first_x || !first_y) {
    throw InputError(std::string("HID device's ") + name_of(out.application) +
                     " application reports no absolute X and Y");
  }
  for (const Field* f : {first_x, first_y}) {
    if (f->logical_max <= f->logical_min) {
      throw InputError("HID descriptor: X/Y logical range " + std::to_string(f->logical_min) +
                       ".." + std::to_string(f->logical_max) + " is empty");
    }
  }
  out.tilt_in_degrees = out.has_tilt && tilt_x_deg && tilt_y_deg;
  if (out.has_tilt && !out.tilt_in_degrees) {
    out.warnings.push_back(
        "the pen's tilt has no angle unit in the descriptor: recorded in the "
        "device's logical units");
  }
  const auto w = extent_m(*first_x), h = extent_m(*first_y);
  if (options.surface_mm) {
    out.surface_m = {(*options.surface_mm)[0] / 1000.0, (*options.surface_mm)[1] / 1000.0};
    out.warnings.push_back(
        w && h ? "surface_mm overrides the descriptor's " + std::to_string(*w * 1000.0) + " x " +
                     std::to_string(*h * 1000.0) + " mm"
               : std::string("the descriptor gives no usable physical size; surface_mm used"));
  } else if (w && h) {
    out.surface_m = {*w, *h};
  } else {
    throw InputError(
        "HID descriptor gives no usable physical size for X/Y (no unit, or not a length); give "
        "the surface's size as surface_mm=WIDTHxHEIGHT");
  }
  return out;
}

std::int64_t field_value(const FieldRef& f, std::span<const std::uint8_t> payload) {
  const std::size_t first = f.bit_offset / 8;
  const std::uint32_t shift = f.bit_offset % 8;
  const std::size_t n = (shift + f.bit_size + 7) / 8;
  std::uint64_t raw = 0;
  for (std::size_t b = 0; b < n; ++b)
    raw |= static_cast<std::uint64_t>(payload[first + b]) << (8 * b);
  raw >>= shift;
  const std::uint64_t mask = f.bit_size >= 64 ? ~0ull : (1ull << f.bit_size) - 1;
  raw &= mask;
  if (f.is_signed && f.bit_size > 0 && f.bit_size < 64 && (raw >> (f.bit_size - 1)) != 0) {
    return static_cast<std::int64_t>(raw) - static_cast<std::int64_t>(1ull << f.bit_size);
  }
  return static_cast<std::int64_t>(raw);
}

ReportParser::ReportParser(Layout layout) : layout_(std::move(layout)) {}

ReportResult ReportParser::parse(std::span<const std::uint8_t> report, Reading& out) {
  const std::uint8_t id = layout_.numbered ? (report.empty() ? 0 : report[0]) : 0;
  if (layout_.numbered && report.empty()) return ReportResult::WrongLength;
  const auto payload = layout_.numbered ? report.subspan(1) : report;
  for (const ReportLayout& r : layout_.reports) {
    if (r.report_id != id) continue;
    if (report.size() != r.bytes) return ReportResult::WrongLength;
    out = layout_.application == Application::Pen ? pen(r, payload) : touch(r, payload);
    return ReportResult::Reading;
  }
  for (const auto& [other, bytes] : layout_.other_reports) {
    if (other == id)
      return report.size() == bytes ? ReportResult::Other : ReportResult::WrongLength;
  }
  return ReportResult::UnknownId;
}

std::array<double, 3> ReportParser::position(const ContactSlot& s,
                                             std::span<const std::uint8_t> p) const {
  const double x = static_cast<double>(field_value(s.x, p) - s.x.logical_min) /
                   (static_cast<double>(s.x.logical_max) - s.x.logical_min);
  const double y = static_cast<double>(s.y.logical_max - field_value(s.y, p)) /
                   (static_cast<double>(s.y.logical_max) - s.y.logical_min);
  return {x * layout_.surface_m[0], y * layout_.surface_m[1], 0.0};
}

namespace {

double fraction(const FieldRef& f, std::span<const std::uint8_t> p) {
  const double span = static_cast<double>(f.logical_max) - f.logical_min;
  if (!(span > 0.0)) return 0.0;
  return std::clamp(static_cast<double>(field_value(f, p) - f.logical_min) / span, 0.0, 1.0);
}

bool flag(const FieldRef& f, std::span<const std::uint8_t> p, bool absent) {
  return f.present ? field_value(f, p) != 0 : absent;
}

}  // namespace

Reading ReportParser::pen(const ReportLayout& r, std::span<const std::uint8_t> p) const {
  const ContactSlot& s = r.slots.front();
  Reading out;
  out.tip = flag(s.tip, p, false);
  // In range is what makes a pen sample (hovering or touching); without the usage, the tip.
  out.in_range = flag(s.in_range, p, out.tip);
  out.valid = out.in_range;
  out.position_m = position(s, p);
  if (s.pressure.present) out.pressure = fraction(s.pressure, p);
  if (r.tilt_x.present && r.tilt_y.present) {
    out.tilt = {r.tilt_x_map.at(field_value(r.tilt_x, p)),
                r.tilt_y_map.at(field_value(r.tilt_y, p))};
  }
  return out;
}

Reading ReportParser::touch(const ReportLayout& r, std::span<const std::uint8_t> p) {
  Reading out;
  std::size_t n = r.slots.size();
  if (r.contact_count.present) {
    const auto count = field_value(r.contact_count, p);
    out.contact_count = static_cast<std::uint32_t>(std::max<std::int64_t>(count, 0));
    if (count > 0) n = std::min<std::size_t>(n, static_cast<std::size_t>(count));
  }
  const ContactSlot* tracked = nullptr;
  const ContactSlot* newcomer = nullptr;
  std::uint32_t newcomer_id = 0;
  down_now_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const ContactSlot& s = r.slots[i];
    const bool down = flag(s.tip, p, flag(s.in_range, p, true)) && flag(s.confidence, p, true);
    if (!down) continue;
    const auto id = s.contact_id.present ? static_cast<std::uint32_t>(field_value(s.contact_id, p))
                                         : static_cast<std::uint32_t>(i);
    down_now_.push_back(id);
    if (tracked_ && *tracked_ == id) tracked = &s;
    const bool was_down =
        std::find(down_before_.begin(), down_before_.end(), id) != down_before_.end();
    if (!newcomer && !was_down) {
      newcomer = &s;
      newcomer_id = id;
    }
  }
  std::swap(down_before_, down_now_);
  if (!tracked) {
    tracked_.reset();
    if (newcomer) {
      tracked = newcomer;
      tracked_ = newcomer_id;
    }
  }
  if (!tracked) return out;
  out.valid = true;
  out.tip = true;
  out.in_range = flag(tracked->in_range, p, true);
  out.position_m = position(*tracked, p);
  out.contact_id = *tracked_;
  if (tracked->pressure.present) out.pressure = fraction(tracked->pressure, p);
  return out;
}

}  // namespace chaserig::acquisition::hid
