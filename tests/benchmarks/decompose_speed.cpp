// CPU cost of decompose on synthetic 240 Hz sessions of 10 s and 10 min (one core), reported per
// second of input so the two lengths can be compared for linear scaling.
#include <benchmark/benchmark.h>

#include "fitting/decompose.hpp"
#include "tests/fitting/synthetic_session.hpp"

namespace {

using namespace chaserig::fitting;

void decompose_session(benchmark::State& state, Method method) {
  testing::SessionSpec spec;
  spec.duration_s = static_cast<double>(state.range(0));
  spec.seed = 11;
  const testing::SyntheticSession s = testing::make_session(spec);
  DecomposeOptions o;
  o.method = method;
  std::size_t found = 0;
  for (auto _ : state) {
    const Decomposition d = decompose(s.raw, o);
    found = d.submovements.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["submovements"] = static_cast<double>(found);
  // Seconds of input per iteration, as a rate: 1 / this is CPU time per second of input.
  state.counters["input_s"] =
      benchmark::Counter(spec.duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

void vector_method(benchmark::State& state) { decompose_session(state, Method::Vector); }
void paper_method(benchmark::State& state) { decompose_session(state, Method::Paper); }

BENCHMARK(vector_method)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(paper_method)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
