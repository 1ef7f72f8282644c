// Throughput of sim: and replay: through the full recorder (presenter, source, session writer,
// fsync cadence) on the manual clock: samples per second of CPU on one core.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "experiments/session_runner.hpp"

namespace {

namespace fs = std::filesystem;
using chaserig::experiments::run_session;
using chaserig::experiments::RunRequest;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("chaserig_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

void BM_SimThroughRecorder(benchmark::State& state) {
  const fs::path dir = scratch("sim");
  const double seconds = static_cast<double>(state.range(0));
  int session = 0;
  std::uint64_t samples = 0;
  for (auto _ : state) {
    RunRequest r;
    r.device_uri = "sim:?rate=240&noise_mm=0.5";
    r.dataset = dir;
    r.session = std::to_string(++session);
    r.duration_s = seconds;
    samples += run_session(r).totals.samples;
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}
BENCHMARK(BM_SimThroughRecorder)->Arg(600)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_ReplayThroughRecorder(benchmark::State& state) {
  const fs::path dir = scratch("replay");
  RunRequest original;
  original.device_uri = "sim:?rate=240&noise_mm=0.5";
  original.dataset = dir;
  original.session = "orig";
  original.duration_s = static_cast<double>(state.range(0));
  const auto source = run_session(original).paths.motion_tsv();
  int session = 0;
  std::uint64_t samples = 0;
  for (auto _ : state) {
    RunRequest r;
    r.device_uri = "replay:" + source.string();
    r.dataset = dir;
    r.session = std::to_string(++session);
    samples += run_session(r).totals.samples;
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}
BENCHMARK(BM_ReplayThroughRecorder)
    ->Arg(600)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
