// The hid: source over transports of the tests' own (no hardware): samples at known positions,
// malformed reports skipped, the hid-recorder raw capture written and replayed through the same
// parser, a device that disappears and returns, and a run recorded then replayed byte for byte.
#include "acquisition/hid/hid_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "acquisition/clock.hpp"
#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/hid/hid_recording.hpp"
#include "acquisition/pipeline/pipeline.hpp"
#include "acquisition/registry.hpp"
#include "acquisition/usb/presence_debounce.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "hid_test_support.hpp"
#include "tests/temp_dir.hpp"

namespace chaserig::acquisition::hid {
namespace {

namespace fs = std::filesystem;
using testing::put;

using testing_support::TempDir;

// A scripted device on the rig clock: reports at their times after the origin; a report with
// `unplug` set makes the read fail once (the device left) and the stream goes on after it. While
// it is away, `presence` says when it is seen plugged in (flickers and duplicates included); it
// opens only when seen, and counts as back once PresenceDebounce says it has settled.
struct Scripted {
  std::int64_t time_us = 0;
  std::vector<std::uint8_t> bytes;
  bool unplug = false;
};
struct Seen {
  std::int64_t time_us;
  bool present;
};

class FakeTransport final : public Transport {
 public:
  FakeTransport(DeviceIdentity id, std::vector<Scripted> script, Clock& clock,
                std::vector<Seen> presence = {})
      : id_(std::move(id)),
        script_(std::move(script)),
        presence_(std::move(presence)),
        clock_(clock) {}
  DeviceIdentity open(TimeNs origin_ns) override {
    if (next_ == 0) origin_ns_ = origin_ns;
    if (!plugged_in()) throw DeviceError("hid: no HID device 28bd:095b is plugged in");
    if (next_ > 0 && refused_opens > 0) {
      --refused_opens;
      throw DeviceError("hid: cannot open /dev/hidraw-test: Permission denied");
    }
    ++opens;
    return id_;
  }
  ReadStatus read(ArrivedReport& out, TimeNs timeout_ns) override {
    if (next_ >= script_.size()) return ReadStatus::EndOfStream;
    const Scripted& s = script_[next_];
    const TimeNs t = origin_ns_ + s.time_us * 1000;
    if (t > clock_.now() + timeout_ns) {
      clock_.sleep_until(clock_.now() + timeout_ns);
      return ReadStatus::Timeout;
    }
    clock_.sleep_until(t);
    ++next_;
    if (s.unplug) return ReadStatus::Error;
    out.arrival_ns = t;
    out.bytes = s.bytes;
    return ReadStatus::Ok;
  }
  DeviceReturn await_return(TimeNs timeout_ns) override {
    clock_.sleep_until(clock_.now() + timeout_ns);
    debounce_.observe(clock_.now(), plugged_in());
    return debounce_.settled(clock_.now()) ? DeviceReturn::Back : DeviceReturn::Absent;
  }
  void close() override {}
  std::string error() const override { return "unplugged"; }
  bool live() const override { return true; }
  int opens = 0;
  int refused_opens = 0;  // reopens refused (permissions not yet applied) before one succeeds

 private:
  bool plugged_in() const {
    bool in = true;
    for (const Seen& p : presence_) {
      if (origin_ns_ + p.time_us * 1000 <= clock_.now()) in = p.present;
    }
    return in;
  }

  DeviceIdentity id_;
  std::vector<Scripted> script_;
  std::vector<Seen> presence_;
  Clock& clock_;
  usb::PresenceDebounce debounce_;
  TimeNs origin_ns_ = 0;
  std::size_t next_ = 0;
};

DeviceIdentity xppen() {
  DeviceIdentity id;
  id.name = "XPPen Artist Pro 16 (Gen2) Pen";
  id.vid = 0x28bd;
  id.pid = 0x095b;
  id.descriptor = testing::real_descriptor("tablet-xppen-artistpro16gen2");
  return id;
}

struct PenPoint {
  std::int64_t time_us;
  double x_m, y_m;
  bool in_range;
};

// A pen stream along a known path at 200 Hz, with a malformed report every 97th.
std::vector<Scripted> pen_script(const std::vector<PenPoint>& path) {
  const Layout l = make_layout(parse_descriptor(xppen().descriptor), {});
  const ReportLayout& r = l.reports[0];
  const ContactSlot& s = r.slots[0];
  std::vector<Scripted> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    auto rep = testing::empty_report(l, r);
    put(rep, true, s.in_range, path[i].in_range ? 1 : 0);
    put(rep, true, s.tip, 1);
    put(rep, true, s.x, testing::logical_x(s.x, path[i].x_m, l.surface_m[0]));
    put(rep, true, s.y, testing::logical_y(s.y, path[i].y_m, l.surface_m[1]));
    put(rep, true, s.pressure, static_cast<std::int64_t>(i % 16384));
    if (i % 97 == 50) {
      auto bad = rep;
      bad.push_back(0);  // one byte too long
      out.push_back({path[i].time_us, bad});
    }
    out.push_back({path[i].time_us, rep});
  }
  return out;
}

std::vector<PenPoint> circle(int n, std::int64_t start_us = 0) {
  std::vector<PenPoint> p;
  for (int i = 0; i < n; ++i) {
    const double a = 0.01 * i;
    p.push_back({start_us + i * 5000 + (i * 37) % 900, 0.17 + 0.1 * std::cos(a),
                 0.1 + 0.08 * std::sin(a), i % 50 != 7});
  }
  return p;
}

TEST(HidSource, SamplesAtKnownPositionsAndMalformedReportsSkipped) {
  ManualClock clock(1'000'000);
  SourceContext ctx;
  ctx.clock = &clock;
  const auto path = circle(400);
  HidSource src(std::make_unique<FakeTransport>(xppen(), pen_script(path), clock), {}, ctx);
  EXPECT_TRUE(src.info().channels.pressure && src.info().channels.tip &&
              src.info().channels.in_range);
  EXPECT_EQ(src.info().position_frame, PositionFrame::Capture);
  src.start(clock.now());
  const TimeNs t0 = clock.now();
  Sample s;
  for (std::size_t i = 0; i < path.size(); ++i) {
    ASSERT_EQ(src.read(s, kNsPerSecond), ReadStatus::Ok) << i;
    EXPECT_EQ(s.sequence, i);
    EXPECT_EQ(s.host_time_ns, t0 + path[i].time_us * 1000);
    EXPECT_EQ(s.valid, path[i].in_range);
    if (s.valid) {
      EXPECT_NEAR(s.position_m[0], path[i].x_m, 1.1e-5);
      EXPECT_NEAR(s.position_m[1], path[i].y_m, 1.1e-5);
    }
    ASSERT_TRUE(s.pressure.has_value());
  }
  EXPECT_EQ(src.read(s, kNsPerSecond), ReadStatus::EndOfStream);
  EXPECT_EQ(src.stats().malformed, 4u);  // i = 50, 147, 244, 341
}

TEST(HidRecording, RoundTripAndMalformedFilesNameFileAndLine) {
  TempDir dir("hid_rec");
  const fs::path file = dir.path() / "pen.hid";
  {
    RecordingWriter w(file, xppen(), {{"usage", "pen"}});
    w.write(0, std::vector<std::uint8_t>{7, 1, 2});
    w.write(1'234'567, std::vector<std::uint8_t>{7, 0xff});
  }
  EXPECT_TRUE(looks_like_recording(file));
  const Recording rec = read_recording(file);
  EXPECT_EQ(rec.device.descriptor, xppen().descriptor);
  EXPECT_EQ(rec.device.vid, 0x28bd);
  EXPECT_EQ(rec.device.pid, 0x095b);
  EXPECT_EQ(rec.device.name, xppen().name);
  EXPECT_EQ(rec.chaserig.at("usage"), "pen");
  ASSERT_EQ(rec.reports.size(), 2u);
  EXPECT_EQ(rec.reports[1].time_us, 1'234'567);
  EXPECT_EQ(rec.reports[1].bytes, (std::vector<std::uint8_t>{7, 0xff}));
  const std::string text = read_text_file(file);
  EXPECT_NE(text.find("E: 000001.234567 2 07 ff\n"), std::string::npos) << text;
  EXPECT_NE(text.find("I: 3 28bd 095b\n"), std::string::npos) << text;

  auto refused = [&](const std::string& body, const std::string& where) {
    const fs::path bad = dir.path() / "bad.hid";
    std::ofstream(bad) << body;
    try {
      read_recording(bad);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string() + ":" + where), std::string::npos)
          << e.what();
    }
  };
  refused("N: x\nI: 3 zz 1\nR: 1 05\n", "2:");
  refused("# c\nR: 3 05 0d\n", "2:");
  refused("R: 2 05 0d\nE: 0.5 1 07\n", "2:");
  refused("N: x\nE: 000000.000000 1 07\n", "2:");
  refused("N: x\n", " no 'R:'");
}

TEST(HidSource, ARecordedDescriptorThatIsMalformedIsRefusedOnReplay) {
  TempDir dir("hid_badrdesc");
  const fs::path file = dir.path() / "broken.hid";
  std::ofstream(file) << "N: broken\nI: 3 1 2\nR: 2 a1 01\n";
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  EXPECT_THROW(open_source("replay:" + file.string(), ctx), InputError);
}

// 100 pen reports, the device unplugged at 1 s, then 100 more from `back_us`.
std::vector<Scripted> unplugged_script(std::int64_t back_us) {
  auto script = pen_script(circle(100));
  auto later = pen_script(circle(100, back_us));
  script.push_back({1'000'000, {}, true});
  script.insert(script.end(), later.begin(), later.end());
  return script;
}

// Polls an inline pipeline until it leaves Running (bounded), counting the polls.
PipelineState run_to_end(Pipeline& pipeline, std::vector<Delivered>& got, int& polls) {
  PipelineState st = PipelineState::Running;
  while (st == PipelineState::Running && ++polls < 100000) st = pipeline.poll(got, 50'000'000);
  return st;
}

TEST(HidSource, ADeviceThatDisappearsAndReturnsLeavesARecordedGap) {
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  const auto script = unplugged_script(2'000'000);  // longer away than 3 reopen tries last
  // Back for 0.05 s at 1.2 s (a flicker, not settled), then for good from 1.5 s, announced twice.
  const std::vector<Seen> presence = {{1'000'000, false},
                                      {1'200'000, true},
                                      {1'250'000, false},
                                      {1'500'000, true},
                                      {1'500'000, true}};
  auto transport = std::make_unique<FakeTransport>(xppen(), script, clock, presence);
  FakeTransport* fake = transport.get();
  HidSource src(std::move(transport), {}, ctx);
  PipelineOptions po;
  po.threaded = false;
  Pipeline pipeline(src, clock, po);
  pipeline.start();
  std::vector<Delivered> got;
  int polls = 0;
  EXPECT_EQ(run_to_end(pipeline, got, polls), PipelineState::Ended) << pipeline.end_reason();
  EXPECT_EQ(got.size(), 200u);
  const DeviceFaults f = pipeline.faults();
  EXPECT_EQ(f.disconnects, 1u);
  EXPECT_EQ(f.reconnects, 1u);
  EXPECT_GT(f.longest_gap_s, 1.4);
  ASSERT_EQ(f.absences.size(), 1u);
  EXPECT_NEAR(f.absences[0].from_s, 1.0, 1e-6);
  // Settled 0.3 s after 1.5 s, seen at the next 50 ms look: the flicker did not count.
  EXPECT_GE(f.absences[0].to_s, 1.8);
  EXPECT_LE(f.absences[0].to_s, 1.85 + 1e-6);
  EXPECT_EQ(pipeline.faults().to_json()["Absences_s"].size(), 1u);
  EXPECT_EQ(fake->opens, 3);                  // the constructor, start() and the one reopen
  EXPECT_EQ(got[100].sample.sequence, 100u);  // the stream goes on numbered
  EXPECT_GE(got[100].sample.host_time_ns, 2 * kNsPerSecond);
}

TEST(HidSource, ADeviceBackButRefusingToOpenIsTriedAgainEachSecond) {
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  auto transport =
      std::make_unique<FakeTransport>(xppen(), unplugged_script(4'500'000), clock,
                                      std::vector<Seen>{{1'000'000, false}, {1'500'000, true}});
  transport->refused_opens = 2;
  HidSource src(std::move(transport), {}, ctx);
  PipelineOptions po;
  po.threaded = false;
  Pipeline pipeline(src, clock, po);
  pipeline.start();
  std::vector<Delivered> got;
  int polls = 0;
  EXPECT_EQ(run_to_end(pipeline, got, polls), PipelineState::Ended);
  EXPECT_EQ(got.size(), 200u);
  const DeviceFaults f = pipeline.faults();
  ASSERT_EQ(f.absences.size(), 1u);
  // Settled at 1.8 s and refused there and a second later: opened at the third try, two
  // seconds after the first (each try waits its second, then the next 50 ms look).
  EXPECT_GE(f.absences[0].to_s, 3.8);
  EXPECT_LE(f.absences[0].to_s, 3.95 + 1e-9);
  EXPECT_EQ(f.reconnects, 1u);
  EXPECT_LT(polls, 1000);  // no spinning while it waits its turn
}

// `hid:` runs over a scripted transport write their raw capture; `replay:` of it gives the same
// motion.tsv and events.tsv, byte for byte.
TEST(HidSource, RecordThenReplayGivesIdenticalSessionFiles) {
  TempDir dir("hid_session");
  const auto script = pen_script(circle(1200));
  set_transport_for_tests(
      [&](Clock& clock) { return std::make_unique<FakeTransport>(xppen(), script, clock); }, false);
  experiments::RunRequest live;
  live.device_uri = "hid:?path=/dev/hidraw-test";
  live.dataset = dir.path();
  live.session = "live";
  live.duration_s = 10.0;
  live.seed = 5;
  const auto a = experiments::run_session(live);
  set_transport_for_tests(nullptr, true);
  const fs::path raw = a.paths.raw_capture("hid");
  ASSERT_TRUE(fs::exists(raw)) << raw;
  EXPECT_EQ(a.totals.samples, 1200u);

  experiments::RunRequest replay = live;
  replay.device_uri = "replay:" + raw.string();
  replay.session = "replay";
  replay.seed = 99;  // the recording's own schedule, not a new one
  const auto b = experiments::run_session(replay);
  EXPECT_FALSE(fs::exists(b.paths.raw_capture("hid")));  // a replay keeps no raw capture
  EXPECT_EQ(read_text_file(a.paths.motion_tsv()), read_text_file(b.paths.motion_tsv()));
  EXPECT_EQ(read_text_file(a.paths.events_tsv()), read_text_file(b.paths.events_tsv()));
  EXPECT_EQ(read_text_file(a.paths.channels_tsv()), read_text_file(b.paths.channels_tsv()));
  EXPECT_NE(read_text_file(a.paths.channels_tsv()).find("finger_pressure"), std::string::npos);
  // The XPPen's tilt has no angle unit: recorded as sent, and the units column says so.
  EXPECT_NE(read_text_file(a.paths.channels_tsv()).find("finger_tilt_x\tn/a\tMISC\tfinger\tn/a"),
            std::string::npos);
}

TEST(HidSource, AStandaloneRecordingRunsUnderTheRunsOwnSchedule) {
  TempDir dir("hid_standalone");
  const fs::path file = dir.path() / "tablet.hid";
  {
    RecordingWriter w(file, xppen(), {});
    for (const auto& s : pen_script(circle(300))) w.write(s.time_us, s.bytes);
  }
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  auto src = open_source("replay:" + file.string(), ctx);
  EXPECT_EQ(src->recorded_stimulus(), nullptr);
  EXPECT_FALSE(src->info().live);
  src->start(clock.now());
  Sample s;
  int n = 0;
  while (src->read(s, kNsPerSecond) == ReadStatus::Ok) ++n;
  EXPECT_EQ(n, 300);
}

TEST(HidScheme, UriFormsAndAbsentDevicesGiveClearMessages) {
  const ResolvedDevice d = resolve_device("hid:056a:0383:AB12?usage=touch");
  EXPECT_EQ(d.uri.path(), "056a:0383:AB12");
  EXPECT_TRUE(d.paced_by_world());
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  EXPECT_THROW(open_source("hid:", ctx), std::invalid_argument);
  EXPECT_THROW(open_source("hid:zz:0383", ctx), std::invalid_argument);
  EXPECT_THROW(open_source("hid:056a:0383?surface_mm=300", ctx), std::invalid_argument);
  EXPECT_THROW(resolve_device("hid:056a:0383?usage=mouse"), std::invalid_argument);
  try {
    open_source("hid:ffff:fffe", ctx);  // no such device here
    ADD_FAILURE() << "opened a device that is not plugged in";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("ffff:fffe"), std::string::npos) << e.what();
  }
}

TEST(HidSource, MapDisplayPutsATouchScreenInTheScreenFrame) {
  DeviceIdentity id;
  id.descriptor = testing::real_descriptor("touch-elo-04e7-0080");
  const Layout l = make_layout(parse_descriptor(id.descriptor), {});
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  ctx.display_size_m = std::array<double, 2>{0.8856, 0.4981};
  SourceOptions o;
  o.map_display = true;
  std::vector<Scripted> script = {{0, testing::touch_report(l, {{0, true, 0.467, 0.2635}})}};
  HidSource src(std::make_unique<FakeTransport>(id, script, clock), o, ctx);
  EXPECT_EQ(src.info().position_frame, PositionFrame::Screen);
  src.start(clock.now());
  Sample s;
  ASSERT_EQ(src.read(s, kNsPerSecond), ReadStatus::Ok);
  EXPECT_NEAR(s.position_m[0], 0.8856 / 2, 1e-4);
  EXPECT_NEAR(s.position_m[1], 0.4981 / 2, 1e-4);
  EXPECT_FALSE(s.pressure.has_value());
}

}  // namespace
}  // namespace chaserig::acquisition::hid
