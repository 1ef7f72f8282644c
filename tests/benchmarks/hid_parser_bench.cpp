// The HID report parser's throughput on real descriptors (../shared/data/real/hid): pen reports
// of the XPPen display and five-finger touch reports of the Wacom DTH-2452 (goal: >= 1,000,000
// reports per second on one core). Run: build/tests/benchmarks/bench_hid_parser
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "acquisition/hid/hid_descriptor.hpp"
#include "acquisition/hid/hid_report.hpp"
#include "fitting/core/json_file.hpp"

namespace {

namespace hid = chaserig::acquisition::hid;

std::vector<std::uint8_t> descriptor(const std::string& name) {
  const auto j =
      chaserig::read_json_file(std::string(CHASERIG_SHARED_DATA) + "/real/hid/" + name + ".json");
  std::vector<std::uint8_t> out;
  const std::string hex = j.at("rdesc").get<std::string>();
  for (std::size_t i = 0; i + 1 < hex.size(); i += 3) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

// 1024 reports of varied content (a pseudo-random walk), so branches are not all predicted.
std::vector<std::vector<std::uint8_t>> reports(const hid::Layout& l) {
  std::vector<std::vector<std::uint8_t>> out;
  std::uint32_t seed = 12345;
  for (int i = 0; i < 1024; ++i) {
    std::vector<std::uint8_t> r(l.reports[0].bytes);
    for (auto& b : r) b = static_cast<std::uint8_t>((seed = seed * 1664525u + 1013904223u) >> 24);
    if (l.numbered) r[0] = l.reports[0].report_id;
    out.push_back(std::move(r));
  }
  return out;
}

void run(benchmark::State& state, const std::string& name) {
  hid::ReportParser parser(hid::make_layout(hid::parse_descriptor(descriptor(name)), {}));
  const auto rs = reports(parser.layout());
  std::size_t i = 0;
  hid::Reading out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(parser.parse(rs[i++ & 1023], out));
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PenReports(benchmark::State& s) { run(s, "tablet-xppen-artistpro16gen2"); }
void BM_TouchReportsFiveFingers(benchmark::State& s) { run(s, "touch-wacom-dth2452"); }
BENCHMARK(BM_PenReports);
BENCHMARK(BM_TouchReportsFiveFingers);

}  // namespace

BENCHMARK_MAIN();
