// A `natnet:` session through the whole program against the loopback emulator, then `replay:` of
// its pcap raw capture: the same motion, channels and events files, byte for byte.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"
#include "tests/acquisition/natnet_emulator.hpp"

namespace chaserig::acquisition {
namespace {

using testing_support::EmulatorOptions;
using testing_support::FrameSpec;
using testing_support::NatNetEmulator;

// Rigid body 3 ("finger") moving along x, untracked every 25th frame.
FrameSpec finger_frame(std::int32_t number) {
  FrameSpec f;
  f.number = number;
  const float x = 0.2f + 0.001f * static_cast<float>(number);
  f.bodies.push_back({3,
                      {x, 1.2f, -0.3f},
                      {0.f, 0.f, 0.6f, 0.8f},
                      0.0004f,
                      std::int16_t(number % 25 != 0 ? 1 : 0)});
  return f;
}

// A whole `natnet:` session through the program against the emulator, then `replay:` of its pcap:
// the same motion, channels and events files, byte for byte (the capture is stamped from the
// session start, and the replay drives the presenter from the session's own events).
TEST(NatNetSession, TheReplayOfALiveRunsCaptureGivesTheSameFilesByteForByte) {
  const auto dir = std::filesystem::temp_directory_path() / "chaserig_natnet_session";
  std::filesystem::remove_all(dir);
  NatNetEmulator emu(EmulatorOptions{{4, 1, 0, 0}, {{"finger", 3, -1, {}}}});
  SteadyClock clock;
  std::atomic<bool> done{false};
  // The feed only has to arrive; nothing is asserted about its timing.
  std::thread feed([&] {
    for (std::int32_t n = 1; !done; ++n) {
      FrameSpec f = finger_frame(n);
      f.mid_exposure_ticks = emu.ticks_at(clock.now() - 3'000'000);
      f.transmit_ticks = emu.ticks_at(clock.now());
      emu.send_frame(f);
      std::this_thread::sleep_for(std::chrono::milliseconds(8));
    }
  });
  experiments::RunRequest live;
  live.device_uri = "natnet:?server=127.0.0.1&command_port=" + std::to_string(emu.command_port()) +
                    "&body=finger";
  live.dataset = dir;
  live.session = "live";
  live.duration_s = 2.0;
  experiments::RunResult a;
  try {
    a = experiments::run_session(live);
  } catch (...) {
    done = true;
    feed.join();
    throw;
  }
  done = true;
  feed.join();
  const auto pcap = a.paths.raw_capture("pcap");
  ASSERT_TRUE(std::filesystem::exists(pcap)) << pcap;
  EXPECT_GT(a.totals.samples, 50u);

  experiments::RunRequest replay = live;
  replay.device_uri = "replay:" + pcap.string();
  replay.session = "replay";
  replay.duration_s.reset();
  replay.seed = 99;  // the session's own schedule, not a new one
  const auto b = experiments::run_session(replay);
  EXPECT_FALSE(std::filesystem::exists(b.paths.raw_capture("pcap")));
  EXPECT_EQ(read_text_file(a.paths.motion_tsv()), read_text_file(b.paths.motion_tsv()));
  EXPECT_EQ(read_text_file(a.paths.channels_tsv()), read_text_file(b.paths.channels_tsv()));
  EXPECT_EQ(read_text_file(a.paths.events_tsv()), read_text_file(b.paths.events_tsv()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace chaserig::acquisition
