// CPU cost of decompose on synthetic 240 Hz sessions of 10 s and 10 min (one core), reported per
// second of input so the two lengths can be compared for linear scaling; and the batch on all
// cores.
#include <benchmark/benchmark.h>

#include "fitting/decompose.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace {

using namespace chaserig::fitting;

void decompose_session(benchmark::State& state, Method method) {
  const auto duration_s = static_cast<double>(state.range(0));
  const RawTrajectory raw = synthetic::sample_trajectory(
      synthetic::simulate_session(ModelParams{}, 11, {.duration_s = duration_s}), duration_s,
      {.seed = 11});
  DecomposeOptions o;
  o.method = method;
  std::size_t found = 0;
  for (auto _ : state) {
    const Decomposition d = decompose(raw, o);
    found = d.submovements.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["submovements"] = static_cast<double>(found);
  // Seconds of input per iteration, as a rate: 1 / this is CPU time per second of input.
  state.counters["input_s"] =
      benchmark::Counter(duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

void vector_method(benchmark::State& state) { decompose_session(state, Method::Vector); }
void paper_method(benchmark::State& state) { decompose_session(state, Method::Paper); }

// Four 60 s sessions through decompose_batch on 1 thread and on all cores (wall time).
void batch(benchmark::State& state) {
  std::vector<RawTrajectory> raws;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    raws.push_back(synthetic::sample_trajectory(
        synthetic::simulate_session(ModelParams{}, seed, {.duration_s = 60.0}), 60.0,
        {.seed = seed}));
  }
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const auto out = decompose_batch(raws, {}, threads);
    benchmark::DoNotOptimize(out.data());
  }
}

BENCHMARK(batch)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(vector_method)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(paper_method)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
