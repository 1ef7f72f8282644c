// The NatNet driver without hardware: the parser on frames of every version (and on truncated,
// oversized and malformed ones), and the source against the loopback server emulator: positions,
// clock mapping within 0.2 ms of the truth, bad packets skipped, drops, errors, raw capture.
#include <gtest/gtest.h>

#include <filesystem>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/natnet/natnet_packet.hpp"
#include "acquisition/registry.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "tests/acquisition/natnet_emulator.hpp"

namespace chaserig::acquisition {
namespace {

using testing_support::EmulatorOptions;
using testing_support::FrameSpec;
using testing_support::NatNetEmulator;
namespace nn = natnet;

const std::vector<nn::Version> kVersions = {{3, 0, 0, 0}, {3, 1, 0, 0}, {4, 0, 0, 0}, {4, 1, 0, 0}};

FrameSpec sample_frame(std::int32_t number, bool tracked = true) {
  FrameSpec f;
  f.number = number;
  for (int i = 0; i < 5; ++i) {
    const float x = 0.1f * static_cast<float>(i) + 0.001f * static_cast<float>(number);
    f.bodies.push_back(
        {i + 1, {x, 1.2f, -0.3f}, {0.f, 0.f, 0.6f, 0.8f}, 0.0004f, std::int16_t(tracked ? 1 : 0)});
  }
  for (int i = 0; i < 50; ++i) {
    f.markers.push_back({(1 << 16) | i,
                         {0.01f * static_cast<float>(i), 0.5f, 0.25f},
                         0.014f,
                         std::int16_t(i % 3 == 0 ? 1 : 2),
                         0.0002f});
  }
  f.marker_set = {{1, 2, 3}, {4, 5, 6}};
  f.mid_exposure_ticks = 1000 + static_cast<std::uint64_t>(number);
  f.timestamp_s = 0.5;
  return f;
}

std::span<const std::uint8_t> payload_of(const std::vector<std::uint8_t>& d) {
  nn::Header h;
  std::span<const std::uint8_t> p;
  EXPECT_EQ(nn::parse_header(d, h, p), nn::ParseStatus::Ok);
  return p;
}

TEST(NatNetParser, FramesOfEveryVersionParse) {
  for (const auto& v : kVersions) {
    SCOPED_TRACE(v.text());
    const FrameSpec spec = sample_frame(42);
    const auto bytes = testing_support::encode_frame(spec, v);
    nn::Frame f;
    ASSERT_EQ(nn::parse_frame(payload_of(bytes), v, f), nn::ParseStatus::Ok);
    EXPECT_EQ(f.frame_number, 42);
    ASSERT_EQ(f.rigid_bodies.size(), 5u);
    EXPECT_EQ(f.rigid_bodies[2].position_m, spec.bodies[2].position_m);
    EXPECT_EQ(f.rigid_bodies[2].orientation_xyzw, spec.bodies[2].orientation_xyzw);
    EXPECT_TRUE(f.rigid_bodies[2].tracking_valid());
    ASSERT_EQ(f.labeled_markers.size(), 50u);
    EXPECT_EQ(f.labeled_markers[7].id, (1 << 16) | 7);
    EXPECT_EQ(f.labeled_markers[7].position_m, spec.markers[7].position_m);
    EXPECT_EQ(f.labeled_markers[7].residual_m, 0.0002f);
    EXPECT_EQ(f.marker_sets.size(), 1u);
    EXPECT_EQ(f.marker_sets[0].name, "all");
    EXPECT_EQ(f.skeletons.size(), 1u);
    EXPECT_EQ(f.skeleton_bones.size(), 1u);
    EXPECT_EQ(f.force_plates, 1);
    EXPECT_EQ(f.assets, v.at_least(4, 1) ? 1 : 0);
    EXPECT_EQ(f.mid_exposure_ticks, 1042u);
    EXPECT_EQ(f.timestamp_s, 0.5);
    EXPECT_EQ(f.precision_timestamp_s, v.at_least(4, 1) ? 12u : 0u);
  }
}

TEST(NatNetParser, ModelDefinitionsAndServerInfo) {
  for (const auto& v : kVersions) {
    SCOPED_TRACE(v.text());
    const auto bytes = testing_support::encode_model_definitions(
        {{"finger", 3, -1, {0, 0, 0}}, {"wand", 9, -1, {0, 0, 0}}}, v);
    nn::ModelDefinitions m;
    ASSERT_EQ(nn::parse_model_definitions(payload_of(bytes), v, m), nn::ParseStatus::Ok);
    ASSERT_EQ(m.rigid_bodies.size(), 2u);
    EXPECT_EQ(m.rigid_bodies[1].name, "wand");
    EXPECT_EQ(m.rigid_bodies[1].id, 9);
    ASSERT_EQ(m.marker_sets.size(), 1u);
    EXPECT_EQ(m.marker_sets[0].marker_names.size(), 2u);
    EXPECT_EQ(m.skipped_descriptions, 1);
  }
  nn::ServerInfo info;
  const auto bytes = testing_support::encode_server_info({4, 1, 0, 0}, 10'000'000, 1511);
  ASSERT_EQ(nn::parse_server_info(payload_of(bytes), info), nn::ParseStatus::Ok);
  EXPECT_EQ(info.app_name, "Motive");
  EXPECT_EQ(info.natnet_version.text(), "4.1.0.0");
  EXPECT_EQ(info.clock_frequency_hz, 10'000'000u);
}

TEST(NatNetParser, EveryTruncationAndExtensionIsRefused) {
  for (const auto& v : kVersions) {
    SCOPED_TRACE(v.text());
    const auto full = testing_support::encode_frame(sample_frame(1), v);
    const auto payload = payload_of(full);
    nn::Frame f;
    for (std::size_t n = 0; n < payload.size(); ++n) {
      EXPECT_NE(nn::parse_frame(payload.first(n), v, f), nn::ParseStatus::Ok) << n;
    }
    std::vector<std::uint8_t> longer(payload.begin(), payload.end());
    longer.push_back(0);
    EXPECT_EQ(nn::parse_frame(longer, v, f), nn::ParseStatus::Oversized);
    // A datagram whose header announces more or less than it holds.
    nn::Header h;
    std::span<const std::uint8_t> p;
    EXPECT_EQ(nn::parse_header(std::span(full).first(full.size() - 1), h, p),
              nn::ParseStatus::Truncated);
    auto extra = full;
    extra.push_back(1);
    EXPECT_EQ(nn::parse_header(extra, h, p), nn::ParseStatus::Oversized);
  }
}

TEST(NatNetParser, WrongSectionSizeOrHugeCountIsMalformed) {
  const nn::Version v{4, 1, 0, 0};
  auto bytes = testing_support::encode_frame(sample_frame(1), v);
  std::vector<std::uint8_t> payload(bytes.begin() + 4, bytes.end());
  nn::Frame f;
  auto bad = payload;
  bad[8] += 1;  // the marker-set section's byte count (after frame number and count)
  EXPECT_NE(nn::parse_frame(bad, v, f), nn::ParseStatus::Ok);
  bad = payload;
  bad[4] = 0xff, bad[5] = 0xff, bad[6] = 0xff, bad[7] = 0x7f;  // 2^31 marker sets
  EXPECT_EQ(nn::parse_frame(bad, v, f), nn::ParseStatus::Truncated);
  bad = payload;
  bad[7] = 0x80;  // a negative count
  EXPECT_EQ(nn::parse_frame(bad, v, f), nn::ParseStatus::Malformed);
}

struct Live {
  explicit Live(nn::Version v, const std::string& extra = "body=finger",
                std::vector<nn::RigidBodyDescription> bodies = {{"wand", 2, -1, {}},
                                                                {"finger", 3, -1, {}}})
      : emu(EmulatorOptions{v, std::move(bodies)}) {
    ctx.clock = &clock;
    uri =
        "natnet:?server=127.0.0.1&command_port=" + std::to_string(emu.command_port()) + "&" + extra;
  }
  // The frame the emulator sends and the rig-clock time of its mid-exposure.
  TimeNs send(std::int32_t number, bool tracked = true) {
    const TimeNs mid = clock.now() - 3'000'000;  // 3 ms of camera and processing latency
    FrameSpec f = sample_frame(number, tracked);
    f.bodies[2].id = 3;
    f.mid_exposure_ticks = emu.ticks_at(mid);
    f.transmit_ticks = emu.ticks_at(clock.now());
    emu.send_frame(f);
    return mid;
  }
  Sample read_one(Source& s) {
    Sample out;
    for (int i = 0; i < 100; ++i) {
      const ReadStatus r = s.read(out, 50'000'000);
      if (r == ReadStatus::Ok) return out;
      EXPECT_EQ(r, ReadStatus::Timeout) << s.error();
    }
    ADD_FAILURE() << "no sample";
    return out;
  }
  SteadyClock clock;
  NatNetEmulator emu;
  SourceContext ctx;
  std::string uri;
};

TEST(NatNetSource, PositionsAndClockOfEveryVersionThroughTheEmulator) {
  for (const auto& v : kVersions) {
    SCOPED_TRACE(v.text());
    Live live(v);
    auto source = open_source(live.uri, live.ctx);
    source->start(live.ctx.clock->now());
    EXPECT_TRUE(source->info().channels.orientation);
    // More round trips than the start needs, so one delayed by a busy machine is outvoted.
    ASSERT_TRUE(live.emu.wait_echoes(24, 10 * kNsPerSecond));
    double worst_s = 0;
    for (std::int32_t n = 100; n < 160; ++n) {
      const TimeNs truth = live.send(n);
      const Sample s = live.read_one(*source);
      EXPECT_EQ(s.sequence, static_cast<std::uint64_t>(n));
      ASSERT_TRUE(s.valid);
      const FrameSpec spec = sample_frame(n);
      EXPECT_EQ(s.position_m[0], static_cast<double>(spec.bodies[2].position_m[0]));
      EXPECT_EQ(s.position_m[1], 1.2f);
      ASSERT_TRUE(s.orientation);
      EXPECT_EQ((*s.orientation)[0], 0.8f);  // w first
      EXPECT_EQ((*s.orientation)[3], 0.6f);
      ASSERT_TRUE(s.arrival_time_ns);
      EXPECT_GE(*s.arrival_time_ns, truth);
      worst_s = std::max(worst_s, std::abs(seconds_from_ns(s.host_time_ns - truth)));
    }
    EXPECT_LT(worst_s, 0.2e-3);
    const auto facts = source->session_facts();
    EXPECT_EQ(facts["NatNetVersion"], v.text());
    EXPECT_LT(facts["ClockMapping"]["Uncertainty_s"].get<double>(), 0.2e-3);
    source->stop();
  }
}

TEST(NatNetSource, BadPacketsAreCountedAndSkippedAndGapsAndOcclusionShow) {
  Live live({4, 1, 0, 0});
  auto source = open_source(live.uri, live.ctx);
  source->start(live.ctx.clock->now());
  live.send(1);
  EXPECT_EQ(live.read_one(*source).sequence, 1u);
  auto frame = testing_support::encode_frame(sample_frame(2), {4, 1, 0, 0});
  live.emu.send(std::vector<std::uint8_t>(frame.begin(), frame.begin() + 40));  // truncated
  auto longer = frame;
  longer.resize(frame.size() + 9, 0xee);  // oversized
  live.emu.send(longer);
  auto bad = frame;
  bad[12] ^= 0x55;  // a section byte count that does not match: malformed
  live.emu.send(bad);
  live.emu.send({0x07});  // shorter than a header
  live.send(5);           // frames 2 to 4 never arrive
  const Sample s = live.read_one(*source);
  EXPECT_EQ(s.sequence, 5u);
  live.send(6, /*tracked=*/false);
  const Sample hidden = live.read_one(*source);
  EXPECT_FALSE(hidden.valid);
  EXPECT_FALSE(hidden.orientation);
  const auto facts = source->session_facts();
  EXPECT_EQ(facts["SkippedPackets"], 4);
  EXPECT_EQ(facts["DroppedFrames"], 3);
  EXPECT_EQ(facts["SkippedPacketReasons"]["truncated"], 2);
  EXPECT_GE(live.emu.keepalives(), 1);
}

TEST(NatNetSource, ByNumericIdAndByMarker) {
  Live by_id({4, 0, 0, 0}, "body=3");
  auto s = open_source(by_id.uri, by_id.ctx);
  s->start(by_id.ctx.clock->now());
  by_id.send(1);
  EXPECT_TRUE(by_id.read_one(*s).valid);
  Live marker({3, 1, 0, 0}, "marker=" + std::to_string((1 << 16) | 4));
  auto m = open_source(marker.uri, marker.ctx);
  m->start(marker.ctx.clock->now());
  EXPECT_FALSE(m->info().channels.orientation);
  marker.send(1);
  const Sample got = marker.read_one(*m);
  EXPECT_TRUE(got.valid);
  EXPECT_EQ(got.position_m[0], 0.04f);
}

TEST(NatNetSource, UnknownBodyListsTheOnesThatExist) {
  Live live({4, 1, 0, 0}, "body=thumb");
  auto source = open_source(live.uri, live.ctx);
  try {
    source->start(live.ctx.clock->now());
    FAIL() << "started";
  } catch (const DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'thumb'"), std::string::npos) << what;
    EXPECT_NE(what.find("wand (id 2), finger (id 3)"), std::string::npos) << what;
  }
}

TEST(NatNetSource, SilentServerNamesAddressAndPort) {
  SteadyClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  auto source = open_source("natnet:?server=127.0.0.1&command_port=9&body=x&timeout=0.3", ctx);
  try {
    source->start(clock.now());
    FAIL() << "started";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(open_source("natnet:?server=127.0.0.1", ctx), InputError);
}

// The raw capture of a live run, replayed through the same parser on a manual clock, gives the
// same samples: positions, sequence, and every time relative to the first sample, to the ns.
TEST(NatNetSource, ReplayOfTheRawCaptureGivesTheSameSamples) {
  const auto dir = std::filesystem::temp_directory_path() / "chaserig_natnet_raw";
  std::filesystem::remove_all(dir);
  std::vector<Sample> live_samples;
  std::filesystem::path pcap;
  {
    // A standalone capture (no session files beside it) tracks its only rigid body.
    Live live({4, 1, 0, 0}, "body=finger", {{"finger", 3, -1, {}}});
    live.ctx.output = SessionOutput{dir, "01", "01", true, std::nullopt};
    auto source = open_source(live.uri, live.ctx);
    source->start(live.ctx.clock->now());
    for (std::int32_t n = 1; n <= 40; ++n) {
      live.send(n, n % 10 != 0);
      if (n == 20) live.emu.send({1, 2, 3});
      live_samples.push_back(live.read_one(*source));
    }
    source->stop();
    pcap = SessionPaths{dir, "01", "01", "natnet", std::nullopt}.raw_capture("pcap");
  }
  ASSERT_TRUE(std::filesystem::exists(pcap));
  ManualClock manual;
  SourceContext ctx;
  ctx.clock = &manual;
  auto replay = open_source("replay:" + pcap.string(), ctx);
  EXPECT_FALSE(replay->info().live);
  replay->start(manual.now());
  std::vector<Sample> again;
  Sample s;
  ReadStatus r;
  while ((r = replay->read(s, 1'000'000'000)) == ReadStatus::Ok) again.push_back(s);
  EXPECT_EQ(r, ReadStatus::EndOfStream);
  ASSERT_EQ(again.size(), live_samples.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    const Sample& a = live_samples[i];
    const Sample& b = again[i];
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.position_m, b.position_m);
    EXPECT_EQ(a.orientation, b.orientation);
    EXPECT_EQ(a.host_time_ns - live_samples[0].host_time_ns,
              b.host_time_ns - again[0].host_time_ns);
    EXPECT_EQ(*a.arrival_time_ns - a.host_time_ns, *b.arrival_time_ns - b.host_time_ns);
  }
  EXPECT_EQ(replay->session_facts()["SkippedPackets"], 1);
  std::filesystem::remove_all(dir);
}

// Multicast, Motive's default: the client joins the group on its local interface (loopback
// here) and takes the frames sent there, while commands still go to the server's command port.
TEST(NatNetSource, MulticastJoinsTheGroupOnTheLocalInterface) {
  EmulatorOptions o{{4, 1, 0, 0}, {{"finger", 3, -1, {}}}};
  o.multicast_group = "239.255.42.99";
  NatNetEmulator emu(o);
  SteadyClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  auto source = open_source(
      "natnet:?server=127.0.0.1&local=127.0.0.1&mode=multicast"
      "&group=239.255.42.99&data_port=" +
          std::to_string(emu.multicast_port()) +
          "&command_port=" + std::to_string(emu.command_port()) + "&body=finger",
      ctx);
  source->start(clock.now());
  for (std::int32_t n = 1; n <= 5; ++n) {
    FrameSpec f = sample_frame(n);
    f.bodies[2].id = 3;
    f.mid_exposure_ticks = emu.ticks_at(clock.now());
    emu.send_frame(f);
    Sample s;
    ReadStatus r = ReadStatus::Timeout;
    for (int i = 0; i < 40 && r == ReadStatus::Timeout; ++i) r = source->read(s, 50'000'000);
    ASSERT_EQ(r, ReadStatus::Ok) << source->error();
    EXPECT_EQ(s.sequence, static_cast<std::uint64_t>(n));
    EXPECT_NEAR(s.position_m[0], 0.2 + 0.001 * n, 1e-6);  // body 3 of sample_frame
  }
  EXPECT_EQ(source->session_facts()["Transport"], "multicast");
  source->stop();
}

}  // namespace
}  // namespace chaserig::acquisition
