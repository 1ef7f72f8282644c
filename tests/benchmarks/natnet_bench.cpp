// The NatNet driver's speed: the parser on a frame of 5 rigid bodies and 50 labelled markers
// (goal: 100,000 frames/s on one core), and packet arrival to the recording loop at 360 Hz
// through the loopback emulator and the threaded pipeline (goal: p99 under 1 ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <thread>

#include "acquisition/natnet/natnet_packet.hpp"
#include "acquisition/pipeline/pipeline.hpp"
#include "acquisition/registry.hpp"
#include "tests/acquisition/natnet_emulator.hpp"

namespace {

using namespace chaserig;
using namespace chaserig::acquisition;
using testing_support::FrameSpec;

FrameSpec big_frame(std::int32_t number) {
  FrameSpec f;
  f.number = number;
  for (int i = 0; i < 5; ++i) {
    f.bodies.push_back(
        {i + 1, {0.1f * static_cast<float>(i), 1.2f, -0.3f}, {0, 0, 0, 1}, 0.0004f, 1});
  }
  for (int i = 0; i < 50; ++i) {
    f.markers.push_back(
        {(1 << 16) | i, {0.01f * static_cast<float>(i), 0.5f, 0.25f}, 0.014f, 2, 0.0002f});
  }
  return f;
}

void BM_ParseFrame(benchmark::State& state) {
  const natnet::Version v{4, 1, 0, 0};
  const auto bytes = testing_support::encode_frame(big_frame(1), v);
  natnet::Frame frame;
  for (auto _ : state) {
    natnet::Header h;
    std::span<const std::uint8_t> payload;
    natnet::parse_header(bytes, h, payload);
    benchmark::DoNotOptimize(natnet::parse_frame(payload, v, frame));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_ParseFrame);

// Arrival (stamped on the transport's thread) to the sample handed to the recording loop.
void BM_ArrivalToWriter360Hz(benchmark::State& state) {
  SteadyClock clock;
  std::vector<double> latency_us;
  for (auto _ : state) {
    testing_support::NatNetEmulator emu({{4, 1, 0, 0}, {{"finger", 1, -1, {}}}});
    SourceContext ctx;
    ctx.clock = &clock;
    auto source =
        open_source("natnet:?server=127.0.0.1&command_port=" + std::to_string(emu.command_port()) +
                        "&body=finger",
                    ctx);
    Pipeline pipeline(*source, clock, PipelineOptions{});
    pipeline.start();
    constexpr int kFrames = 1080;  // 3 s at 360 Hz
    std::thread server([&] {
      const TimeNs start = clock.now();
      for (int n = 1; n <= kFrames; ++n) {
        clock.sleep_until(start + n * kNsPerSecond / 360);
        FrameSpec f = big_frame(n);
        f.mid_exposure_ticks = emu.ticks_at(clock.now() - 2'000'000);
        emu.send_frame(f);
      }
    });
    std::vector<Delivered> batch;
    std::size_t got = 0;
    while (got < static_cast<std::size_t>(kFrames)) {
      batch.clear();
      if (pipeline.poll(batch, 100'000'000) != PipelineState::Running) break;
      const TimeNs now = clock.now();
      for (const auto& d : batch) {
        latency_us.push_back(1e-3 * static_cast<double>(now - *d.sample.arrival_time_ns));
      }
      got += batch.size();
    }
    server.join();
    pipeline.stop();
  }
  std::sort(latency_us.begin(), latency_us.end());
  auto pct = [&](double p) {
    return latency_us.empty() ? 0.0
                              : latency_us[static_cast<std::size_t>(
                                    p * static_cast<double>(latency_us.size() - 1))];
  };
  state.counters["samples"] = static_cast<double>(latency_us.size());
  state.counters["p50_us"] = pct(0.50);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = latency_us.empty() ? 0.0 : latency_us.back();
}
BENCHMARK(BM_ArrivalToWriter360Hz)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
