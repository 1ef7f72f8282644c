// The acquisition pipeline: every sample keeps its own time through the thread and queue, a
// stalled writer loses nothing up to the queue bound and counts what it loses beyond it, the
// reconnect policy, and the mapping into the screen frame.
#include "acquisition/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace chaserig::acquisition {
namespace {

// Delivers `total` samples 0.5 ms apart (a 2 kHz device: its own times, not the reader's) as fast
// as it is read; holds at sample `hold_at` until released; fails once at `fail_at`.
class ScriptedSource final : public Source {
 public:
  explicit ScriptedSource(int total, int hold_at = -1, int fail_at = -1, bool reopens = true)
      : total_(total), hold_at_(hold_at), fail_at_(fail_at), reopens_(reopens) {
    info_.scheme = "scripted";
  }
  const SourceInfo& info() const override { return info_; }
  void start(TimeNs) override {
    if (starts_++ > 0 && !reopens_) throw std::runtime_error("gone for good");
  }
  void stop() override {}
  std::string error() const override { return "scripted failure"; }
  ReadStatus read(Sample& out, TimeNs) override {
    if (k_ == fail_at_ && !failed_) {
      failed_ = true;
      return ReadStatus::Error;
    }
    if (k_ == hold_at_ && !release.load()) {
      held.store(true);
      std::this_thread::yield();
      return ReadStatus::Timeout;
    }
    if (k_ >= total_) {
      exhausted.store(true);
      return ReadStatus::EndOfStream;
    }
    out = Sample{};
    out.host_time_ns = static_cast<TimeNs>(k_) * 500'000;
    out.sequence = static_cast<std::uint64_t>(k_);
    out.valid = true;
    out.position_m = {1e-3 * k_, 0.0, 0.0};
    ++k_;
    return ReadStatus::Ok;
  }

  std::atomic<bool> release{false}, held{false}, exhausted{false};

 private:
  SourceInfo info_;
  int total_, hold_at_, fail_at_;
  bool reopens_;
  int k_ = 0, starts_ = 0;
  bool failed_ = false;
};

// Everything the pipeline delivers until it ends, polling as a 60 Hz frame loop would (no wait).
std::vector<Delivered> drain(Pipeline& p, PipelineState& final_state) {
  std::vector<Delivered> all;
  for (;;) {
    const PipelineState st = p.poll(all, 0);
    if (st != PipelineState::Running) {
      final_state = st;
      return all;
    }
    std::this_thread::yield();
  }
}

TEST(Pipeline, ThreadedKeepsEverySamplesOwnTime) {
  ScriptedSource source(2000);  // one second at 2 kHz
  SteadyClock clock;
  Pipeline pipeline(source, clock, {});
  pipeline.start();
  PipelineState st{};
  const auto all = drain(pipeline, st);
  EXPECT_EQ(st, PipelineState::Ended);
  EXPECT_EQ(pipeline.end_reason(), "end of stream");
  ASSERT_EQ(all.size(), 2000u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    ASSERT_EQ(all[i].sample.host_time_ns, static_cast<TimeNs>(i) * 500'000) << i;
    ASSERT_EQ(all[i].dropped_before, 0u);
  }
  EXPECT_FALSE(pipeline.faults().any());
}

TEST(Pipeline, StalledWriterLosesNothingUpToTheBoundThenCountsDrops) {
  // The default bound holds a 2 s stall at 2 kHz whole.
  {
    ScriptedSource source(4000, -1);
    SteadyClock clock;
    Pipeline pipeline(source, clock, {});
    pipeline.start();
    while (!source.exhausted.load()) std::this_thread::yield();  // the writer is stalled
    PipelineState st{};
    EXPECT_EQ(drain(pipeline, st).size(), 4000u);
    EXPECT_EQ(pipeline.faults().queue_overflow, 0u);
  }
  // Past the bound, new samples are dropped, counted, and reported with the next one delivered.
  ScriptedSource source(251, 250);
  SteadyClock clock;
  PipelineOptions options;
  options.queue_capacity = 100;
  Pipeline pipeline(source, clock, options);
  pipeline.start();
  while (!source.held.load()) std::this_thread::yield();
  source.release.store(true);
  while (!source.exhausted.load()) std::this_thread::yield();
  PipelineState st{};
  const auto all = drain(pipeline, st);
  ASSERT_EQ(all.size(), 100u);  // the 251st arrived while the queue was still full
  EXPECT_EQ(pipeline.faults().queue_overflow, 151u);
  EXPECT_TRUE(pipeline.faults().any());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].sample.sequence, i);
}

TEST(Pipeline, OverflowIsReportedWithTheNextDeliveredSample) {
  ScriptedSource source(160, 150);
  SteadyClock clock;
  PipelineOptions options;
  options.queue_capacity = 100;
  Pipeline pipeline(source, clock, options);
  pipeline.start();
  while (!source.held.load()) std::this_thread::yield();
  std::vector<Delivered> first;
  pipeline.poll(first, 0);  // the writer catches up: the queue is empty again
  ASSERT_EQ(first.size(), 100u);
  source.release.store(true);
  PipelineState st{};
  const auto rest = drain(pipeline, st);
  ASSERT_EQ(rest.size(), 10u);
  EXPECT_EQ(rest[0].sample.sequence, 150u);
  EXPECT_EQ(rest[0].dropped_before, 50u);  // samples 100-149 overflowed
  EXPECT_EQ(pipeline.faults().queue_overflow, 50u);
}

// Runs `source` inline on a manual clock to its end: what was delivered, and how it ended.
struct InlineRun {
  std::size_t delivered = 0;
  PipelineState state{};
  DeviceFaults faults;
  std::string reason;
};
InlineRun run_inline(Source& source) {
  ManualClock clock;
  PipelineOptions options;
  options.threaded = false;
  Pipeline pipeline(source, clock, options);
  pipeline.start();
  InlineRun r;
  r.delivered = drain(pipeline, r.state).size();
  r.faults = pipeline.faults();
  r.reason = pipeline.end_reason();
  return r;
}

TEST(Pipeline, InlineReconnectsOnceThenFailsWhenTheDeviceIsGone) {
  ScriptedSource returns(10, -1, 5);
  const InlineRun a = run_inline(returns);
  EXPECT_EQ(a.delivered, 10u);
  EXPECT_EQ(a.state, PipelineState::Ended);
  EXPECT_EQ(a.faults.disconnects, 1u);
  EXPECT_EQ(a.faults.reconnects, 1u);
  ScriptedSource gone(10, -1, 5, false);
  const InlineRun b = run_inline(gone);
  EXPECT_EQ(b.delivered, 5u);
  EXPECT_EQ(b.state, PipelineState::Failed);
  EXPECT_EQ(b.reason, "device error: scripted failure");
}

TEST(Pipeline, MapsIntoTheScreenFrameAndKeepsTheRawPosition) {
  ScriptedSource source(3);
  ManualClock clock;
  PipelineOptions options;
  options.threaded = false;
  FrameMapping m;
  m.m = {{{0, -1, 0, 0.5}, {1, 0, 0, 0.25}, {0, 0, 1, 0}}};  // 90 degrees about z, then shifted
  options.to_screen = m;
  Pipeline pipeline(source, clock, options);
  pipeline.start();
  PipelineState st{};
  const auto all = drain(pipeline, st);
  ASSERT_EQ(all.size(), 3u);
  const Sample& s = all[2].sample;
  ASSERT_TRUE(s.capture_position_m);
  EXPECT_DOUBLE_EQ((*s.capture_position_m)[0], 2e-3);
  EXPECT_DOUBLE_EQ(s.position_m[0], 0.5);
  EXPECT_DOUBLE_EQ(s.position_m[1], 0.25 + 2e-3);
}

}  // namespace
}  // namespace chaserig::acquisition
