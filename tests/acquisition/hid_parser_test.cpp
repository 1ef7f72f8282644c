// The HID descriptor and report parsers on real devices' descriptors (../shared/data/real/hid:
// an XPPen pen display, Wacom and Elo touch screens, a Xiaomi mouse): reports encoded for known
// paths decode to the known positions in metres; report ids, units, malformed input, touch rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "acquisition/hid/hid_descriptor.hpp"
#include "acquisition/hid/hid_report.hpp"
#include "fitting/core/errors.hpp"
#include "hid_test_support.hpp"

namespace chaserig::acquisition::hid {
namespace {

using testing::Contact;
using testing::empty_report;
using testing::put;
using testing::real_descriptor;
using testing::touch_report;

Layout layout_of(const std::string& name, LayoutOptions o = {}) {
  return make_layout(parse_descriptor(real_descriptor(name)), o);
}

TEST(HidDescriptor, PenDisplayWithReportIdPushPopInchesAndExponent) {
  const Descriptor d = parse_descriptor(real_descriptor("tablet-xppen-artistpro16gen2"));
  EXPECT_TRUE(d.numbered);
  EXPECT_EQ(d.report_bytes(ReportKind::Input, 7), 1u + 9u);  // id, flags, X, Y, pressure, tilts
  ASSERT_GE(d.collections.size(), 2u);
  EXPECT_EQ(d.collections[0].usage, kUsagePen);
  EXPECT_EQ(d.collections[0].type, 1);
  const Layout l = layout_of("tablet-xppen-artistpro16gen2");
  EXPECT_EQ(l.application, Application::Pen);
  ASSERT_EQ(l.reports.size(), 1u);
  EXPECT_EQ(l.reports[0].report_id, 7);
  // 13567 and 8480 thousandths of an inch (Push/Pop scopes the unit to X and Y).
  EXPECT_NEAR(l.surface_m[0], 0.34460, 1e-5);
  EXPECT_NEAR(l.surface_m[1], 0.21539, 1e-5);
  EXPECT_TRUE(l.has_pressure);
  EXPECT_TRUE(l.reports[0].tilt_x.present && l.reports[0].tilt_x.is_signed);
}

TEST(HidReport, PenPathDecodesToKnownPositionsInMetres) {
  const Layout l = layout_of("tablet-xppen-artistpro16gen2");
  ReportParser parser(l);
  const ReportLayout& r = l.reports[0];
  const ContactSlot& s = r.slots[0];
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * std::numbers::pi * i / 200.0;
    const double x = 0.17 + 0.1 * std::cos(a), y = 0.1 + 0.08 * std::sin(a);
    auto rep = empty_report(l, r);
    put(rep, true, s.in_range, 1);
    put(rep, true, s.tip, i % 2);
    put(rep, true, s.x, testing::logical_x(s.x, x, l.surface_m[0]));
    put(rep, true, s.y, testing::logical_y(s.y, y, l.surface_m[1]));
    put(rep, true, s.pressure, 8191);
    put(rep, true, r.tilt_x, -30);
    put(rep, true, r.tilt_y, 45);
    Reading out;
    ASSERT_EQ(parser.parse(rep, out), ReportResult::Reading);
    EXPECT_TRUE(out.valid);  // hovering or touching
    EXPECT_EQ(out.tip, i % 2 == 1);
    // One logical step is 10.5 um on this surface.
    EXPECT_NEAR(out.position_m[0], x, 1.1e-5);
    EXPECT_NEAR(out.position_m[1], y, 1.1e-5);
    EXPECT_EQ(out.position_m[2], 0.0);
    EXPECT_NEAR(*out.pressure, 0.5, 1e-4);
    // Its tilt has no angle unit: the logical values, as sent.
    ASSERT_TRUE(out.tilt.has_value());
    EXPECT_FALSE(l.tilt_in_degrees);
    EXPECT_EQ((*out.tilt)[0], -30.0);
    EXPECT_EQ((*out.tilt)[1], 45.0);
  }
  auto away = empty_report(l, r);
  Reading out;
  ASSERT_EQ(parser.parse(away, out), ReportResult::Reading);
  EXPECT_FALSE(out.valid);  // out of range: n/a
}

TEST(HidReport, FrameOriginIsLogicalMinXAndMaxY) {
  const Layout l = layout_of("tablet-xppen-artistpro16gen2");
  ReportParser parser(l);
  const ContactSlot& s = l.reports[0].slots[0];
  auto rep = empty_report(l, l.reports[0]);
  put(rep, true, s.in_range, 1);
  put(rep, true, s.x, 0);
  put(rep, true, s.y, 32767);
  Reading out;
  ASSERT_EQ(parser.parse(rep, out), ReportResult::Reading);
  EXPECT_EQ(out.position_m[0], 0.0);
  EXPECT_EQ(out.position_m[1], 0.0);
  put(rep, true, s.x, 32767);
  put(rep, true, s.y, 0);
  ASSERT_EQ(parser.parse(rep, out), ReportResult::Reading);
  EXPECT_NEAR(out.position_m[0], l.surface_m[0], 1e-12);
  EXPECT_NEAR(out.position_m[1], l.surface_m[1], 1e-12);  // HID Y runs down, ours up
}

TEST(HidReport, MalformedReportsAreCountedAndNeverShiftOthers) {
  const Layout l = layout_of("tablet-xppen-artistpro16gen2");
  ReportParser parser(l);
  const ContactSlot& s = l.reports[0].slots[0];
  auto good = empty_report(l, l.reports[0]);
  put(good, true, s.in_range, 1);
  put(good, true, s.x, 16384);
  put(good, true, s.y, 16384);
  Reading out;
  const std::vector<std::uint8_t> shorter(good.begin(), good.begin() + 8);
  auto longer = good;
  longer.push_back(0);
  auto unknown = good;
  unknown[0] = 9;
  EXPECT_EQ(parser.parse(shorter, out), ReportResult::WrongLength);
  EXPECT_EQ(parser.parse(longer, out), ReportResult::WrongLength);
  EXPECT_EQ(parser.parse(unknown, out), ReportResult::UnknownId);
  EXPECT_EQ(parser.parse({}, out), ReportResult::WrongLength);
  ASSERT_EQ(parser.parse(good, out), ReportResult::Reading);
  EXPECT_NEAR(out.position_m[0], l.surface_m[0] / 2, 2e-5);
}

TEST(HidDescriptor, WacomTouchWithFiveFingersInCentimetres) {
  const Layout l = layout_of("touch-wacom-dth2452");
  EXPECT_EQ(l.application, Application::Touch);
  ASSERT_EQ(l.reports.size(), 1u);
  EXPECT_EQ(l.reports[0].report_id, 12);
  EXPECT_EQ(l.reports[0].slots.size(), 5u);
  EXPECT_TRUE(l.reports[0].contact_count.present);
  EXPECT_NEAR(l.surface_m[0], 0.5270, 1e-9);
  EXPECT_NEAR(l.surface_m[1], 0.2965, 1e-9);
  // The vendor input report (id 0x13, another application) is known and skipped silently.
  ReportParser parser(l);
  std::vector<std::uint8_t> vendor(1 + 63, 0);
  vendor[0] = 0x13;
  Reading out;
  EXPECT_EQ(parser.parse(vendor, out), ReportResult::Other);
  EXPECT_THROW(layout_of("touch-wacom-dth2452", {Application::Pen, std::nullopt}), InputError);
}

TEST(HidDescriptor, EloTouchWithoutReportIdsAndUnnamedFingers) {
  const Layout l = layout_of("touch-elo-04e7-0080");
  EXPECT_FALSE(l.numbered);
  ASSERT_EQ(l.reports.size(), 1u);
  EXPECT_EQ(l.reports[0].slots.size(), 4u);  // only the first Finger names its usage
  EXPECT_TRUE(l.reports[0].contact_count.present);
  EXPECT_NEAR(l.surface_m[0], 0.934, 1e-9);
  EXPECT_NEAR(l.surface_m[1], 0.527, 1e-9);
}

TEST(HidDescriptor, AMouseIsRefusedSayingItHasNoAbsolutePosition) {
  const Descriptor d = parse_descriptor(real_descriptor("mouse-mi-wireless"));
  EXPECT_TRUE(d.numbered);
  EXPECT_GT(d.report_bytes(ReportKind::Input, 1), 0u);
  EXPECT_GT(d.report_bytes(ReportKind::Input, 2), 0u);
  EXPECT_GT(d.report_bytes(ReportKind::Input, 3), 0u);
  try {
    make_layout(d, {});
    FAIL() << "a mouse was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no absolute position"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mouse"), std::string::npos) << e.what();
  }
}

TEST(HidDescriptor, MalformedDescriptorsAreRefused) {
  const std::vector<std::vector<std::uint8_t>> bad = {
      {0x05},                                            // item data past the end
      {0xc0},                                            // end collection without a collection
      {0xa1, 0x01},                                      // collection never closed
      {0xb4},                                            // pop without push
      {0xa4},                                            // push never popped
      {0x85, 0x00},                                      // report id 0
      {0x19, 0x05, 0x29, 0x01},                          // usage maximum below the minimum
      {0xfe, 0x05, 0x00, 0x01},                          // long item past the end
      {0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01},  // a report id after unnumbered items
  };
  for (const auto& b : bad) EXPECT_THROW(parse_descriptor(b), InputError) << b.size();
  // A long item is skipped.
  const std::vector<std::uint8_t> longitem = {0xfe, 0x02, 0x10, 0xaa, 0xbb, 0x05, 0x01};
  EXPECT_NO_THROW(parse_descriptor(longitem));
}

// A minimal absolute digitizer, with a unit of our choosing.
std::vector<std::uint8_t> pen_descriptor(std::uint8_t unit, std::uint8_t exponent) {
  return {0x05, 0x0d,     0x09, 0x02, 0xa1, 0x01, 0x09, 0x32, 0x15, 0x00, 0x25, 0x01,
          0x75, 0x01,     0x95, 0x01, 0x81, 0x02, 0x95, 0x07, 0x81, 0x03, 0x05, 0x01,
          0x09, 0x30,     0x09, 0x31, 0x26, 0xe8, 0x03, 0x46, 0xe8, 0x03, 0x65, unit,
          0x55, exponent, 0x75, 0x10, 0x95, 0x02, 0x81, 0x02, 0xc0};
}

TEST(HidDescriptor, UnitsAndExponentsGiveMetres) {
  // 1000 physical units of 0.1 cm, 0.001 inch and 0.01 cm.
  EXPECT_NEAR(make_layout(parse_descriptor(pen_descriptor(0x11, 0x0f)), {}).surface_m[0], 1.0,
              1e-12);  // 1000 x 0.1 cm
  EXPECT_NEAR(make_layout(parse_descriptor(pen_descriptor(0x13, 0x0d)), {}).surface_m[0], 0.0254,
              1e-12);  // 1000 x 0.001 in
  EXPECT_NEAR(make_layout(parse_descriptor(pen_descriptor(0x11, 0x0e)), {}).surface_m[1], 0.1,
              1e-12);  // 1000 x 0.01 cm
}

TEST(HidDescriptor, SurfaceMmOverridesNoOrBogusUnitsWithAWarning) {
  // No unit, and a unit that is not a length (degrees): refused without surface_mm.
  EXPECT_THROW(make_layout(parse_descriptor(pen_descriptor(0x00, 0x00)), {}), InputError);
  EXPECT_THROW(make_layout(parse_descriptor(pen_descriptor(0x14, 0x00)), {}), InputError);
  const Layout l = make_layout(parse_descriptor(pen_descriptor(0x00, 0x00)),
                               {std::nullopt, std::array<double, 2>{300.0, 200.0}});
  EXPECT_DOUBLE_EQ(l.surface_m[0], 0.3);
  EXPECT_DOUBLE_EQ(l.surface_m[1], 0.2);
  EXPECT_EQ(l.warnings.size(), 1u);
  const Layout o = make_layout(parse_descriptor(real_descriptor("touch-elo-04e7-0080")),
                               {std::nullopt, std::array<double, 2>{900.0, 500.0}});
  EXPECT_DOUBLE_EQ(o.surface_m[0], 0.9);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("overrides"), std::string::npos);
}

// The minimal pen with X and Y tilt of -90..90 logical over a physical range and unit given.
std::vector<std::uint8_t> tilted_pen_descriptor(std::uint8_t tilt_unit) {
  auto d = pen_descriptor(0x11, 0x0f);
  d.pop_back();  // the end of the collection, after the tilt
  const std::vector<std::uint8_t> tilt = {0x05, 0x0d, 0x09, 0x3d, 0x09, 0x3e, 0x15, 0xa6, 0x25,
                                          0x5a, 0x36, 0xd8, 0xdc, 0x46, 0x28, 0x23, 0x65, tilt_unit,
                                          0x55, 0x0e, 0x75, 0x08, 0x95, 0x02, 0x81, 0x02, 0xc0};
  d.insert(d.end(), tilt.begin(), tilt.end());
  return d;
}

TEST(HidReport, PenTiltInDegreesFromItsUnitOrInLogicalUnitsWithAWarning) {
  // Physical -9000..9000 of 0.01 degree (English rotation): logical v is v degrees.
  const Layout l = make_layout(parse_descriptor(tilted_pen_descriptor(0x14)), {});
  EXPECT_TRUE(l.has_tilt);
  EXPECT_TRUE(l.tilt_in_degrees);
  EXPECT_TRUE(l.warnings.empty());
  const ReportLayout& r = l.reports[0];
  ReportParser parser(l);
  auto rep = empty_report(l, r);
  put(rep, false, r.slots[0].in_range, 1);
  put(rep, false, r.slots[0].x, 500);
  put(rep, false, r.slots[0].y, 500);
  put(rep, false, r.tilt_x, 30);
  put(rep, false, r.tilt_y, -45);
  Reading out;
  ASSERT_EQ(parser.parse(rep, out), ReportResult::Reading);
  ASSERT_TRUE(out.tilt.has_value());
  EXPECT_NEAR((*out.tilt)[0], 30.0, 1e-9);
  EXPECT_NEAR((*out.tilt)[1], -45.0, 1e-9);
  // Radians (SI rotation): 0.01 rad per physical unit.
  const Layout rad = make_layout(parse_descriptor(tilted_pen_descriptor(0x12)), {});
  EXPECT_TRUE(rad.tilt_in_degrees);
  EXPECT_NEAR(rad.reports[0].tilt_x_map.at(1), 100 * 0.01 * 180.0 / std::numbers::pi, 1e-9);
  // No angle unit: the logical value, said in a warning.
  const Layout none = make_layout(parse_descriptor(tilted_pen_descriptor(0x00)), {});
  EXPECT_TRUE(none.has_tilt);
  EXPECT_FALSE(none.tilt_in_degrees);
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_NE(none.warnings[0].find("tilt"), std::string::npos);
  EXPECT_NEAR(none.reports[0].tilt_x_map.at(30), 30.0, 1e-12);
  // The XPPen's real descriptor declares tilt too.
  EXPECT_TRUE(layout_of("tablet-xppen-artistpro16gen2").has_tilt);
}

TEST(HidTouch, TracksTheFirstContactUntilItLiftsThenTheNextToTouch) {
  for (const char* name : {"touch-wacom-dth2452", "touch-elo-04e7-0080"}) {
    SCOPED_TRACE(name);
    const Layout l = layout_of(name);
    ReportParser parser(l);
    auto step = [&](const std::vector<Contact>& c) {
      Reading out;
      EXPECT_EQ(parser.parse(touch_report(l, c), out), ReportResult::Reading);
      return out;
    };
    // Contact id 0 touches first: tracked.
    Reading r = step({{0, true, 0.10, 0.10}});
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(*r.contact_id, 0u);
    EXPECT_NEAR(r.position_m[0], 0.10, 1e-4);
    EXPECT_NEAR(r.position_m[1], 0.10, 1e-4);
    // A second contact comes down; the first is still tracked, wherever it is in the report.
    r = step({{5, true, 0.30, 0.20}, {0, true, 0.12, 0.11}});
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(*r.contact_id, 0u);
    EXPECT_NEAR(r.position_m[0], 0.12, 1e-4);
    // The first lifts: n/a, and the second, down all along, never takes over mid-stroke.
    r = step({{5, true, 0.31, 0.20}, {0, false, 0.12, 0.11}});
    EXPECT_FALSE(r.valid);
    r = step({{5, true, 0.32, 0.20}});
    EXPECT_FALSE(r.valid);
    // The second lifts and touches again: now it is the tracked one.
    r = step({});
    EXPECT_FALSE(r.valid);
    r = step({{5, true, 0.40, 0.25}});
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(*r.contact_id, 5u);
    EXPECT_NEAR(r.position_m[0], 0.40, 1e-4);
    EXPECT_NEAR(r.position_m[1], 0.25, 1e-4);
    // A new contact touching while it is down is not followed.
    r = step({{5, true, 0.41, 0.25}, {2, true, 0.05, 0.05}});
    EXPECT_EQ(*r.contact_id, 5u);
  }
}

}  // namespace
}  // namespace chaserig::acquisition::hid
