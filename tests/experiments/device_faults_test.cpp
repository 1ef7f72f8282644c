// Device faults through the fault-injecting source: each is flagged, recorded as a gap or an
// invalid sample, reported at the end, and the session goes on (or ends cleanly, data kept).
#include <gtest/gtest.h>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig::experiments {
namespace {

RunResult run_faulty(const testing_support::TempDir& dir, const std::string& faults,
                     const std::string& session) {
  RunRequest r;
  r.device_uri = "fault:?rate=100&noise_mm=0&" + faults;
  r.dataset = dir.path();
  r.subject = "01";
  r.session = session;
  r.duration_s = 6.0;
  return run_session(r);
}

TEST(DeviceFaults, StallIsAGapAndTheSessionGoesOn) {
  testing_support::TempDir dir("fault_stall");
  const auto r = run_faulty(dir, "stall_at=2&stall_s=1.5", "a");
  EXPECT_EQ(r.stop_reason, "duration reached");
  EXPECT_EQ(r.faults.stalls, 1u);
  EXPECT_NEAR(r.faults.longest_gap_s, 1.5, 0.02);
  const auto rec = acquisition::read_motion(r.paths.motion_tsv());
  EXPECT_GT(rec.latency_s.back(), 5.9);  // recording resumed after the stall
  double gap = 0;
  for (std::size_t i = 1; i < rec.latency_s.size(); ++i) {
    gap = std::max(gap, rec.latency_s[i] - rec.latency_s[i - 1]);
  }
  EXPECT_NEAR(gap, 1.5, 0.02);
  const auto sidecar = read_json_file(r.paths.events_json());
  EXPECT_EQ(sidecar["ChaseRig"]["DeviceFaults"]["Stalls"], 1);
}

TEST(DeviceFaults, NonFiniteAndOutOfRangeValuesBecomeInvalidSamples) {
  testing_support::TempDir dir("fault_values");
  const auto r = run_faulty(dir, "nan_at=1&inf_at=2&range_at=3", "a");
  EXPECT_EQ(r.faults.non_finite, 2u);
  EXPECT_EQ(r.faults.out_of_range, 1u);
  EXPECT_EQ(r.totals.invalid, 3u);
  EXPECT_EQ(r.totals.samples, 600u);  // nothing lost: each bad sample is an n/a row
  const auto rec = acquisition::read_motion(r.paths.motion_tsv());
  EXPECT_EQ(std::count(rec.valid.begin(), rec.valid.end(), false), 3);
}

TEST(DeviceFaults, TimeGoingBackwardsIsRefused) {
  testing_support::TempDir dir("fault_back");
  const auto r = run_faulty(dir, "backwards_at=2", "a");
  EXPECT_EQ(r.faults.time_backwards, 1u);
  const auto rec = acquisition::read_motion(r.paths.motion_tsv());  // would throw if unsorted
  EXPECT_EQ(rec.latency_s.size(), 599u);
}

TEST(DeviceFaults, DisconnectIsReopenedWhereTheDeviceAllows) {
  testing_support::TempDir dir("fault_disc");
  const auto r = run_faulty(dir, "disconnect_at=2", "a");
  EXPECT_EQ(r.faults.disconnects, 1u);
  EXPECT_EQ(r.faults.reconnects, 1u);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.stop_reason, "duration reached");
}

TEST(DeviceFaults, PermanentDisconnectEndsCleanlyWithDataKept) {
  testing_support::TempDir dir("fault_gone");
  const auto r = run_faulty(dir, "disconnect_at=2&reconnect=0", "a");
  EXPECT_EQ(r.exit_code, kExitDevice);
  EXPECT_NE(r.stop_reason.find("device error"), std::string::npos);
  const auto rec = acquisition::read_motion(r.paths.motion_tsv());
  EXPECT_NEAR(rec.latency_s.back(), 2.0, 0.02);
  const auto events = acquisition::read_events(r.paths.events_tsv());
  ASSERT_FALSE(events.empty());
  EXPECT_LE(events.back().onset_s + events.back().duration_s, 2.01);
}

TEST(DeviceFaults, TheSessionEndsWithItsDevicesStream) {
  // The stream ends at 4 s of a 10 s run: events, totals and rates describe what was recorded.
  testing_support::TempDir dir("fault_end");
  RunRequest r;
  r.device_uri = "fault:?rate=240&end_at=4";
  r.dataset = dir.path();
  r.duration_s = 10.0;
  const auto result = run_session(r);
  EXPECT_EQ(result.stop_reason, "end of stream");
  const auto rec = acquisition::read_motion(result.paths.motion_tsv());
  EXPECT_LE(rec.latency_s.back(), 4.0);
  EXPECT_NEAR(result.duration_s, rec.latency_s.back(), 1e-6);
  const auto events = acquisition::read_events(result.paths.events_tsv());
  ASSERT_FALSE(events.empty());
  EXPECT_LE(events.back().onset_s, rec.latency_s.back());
  EXPECT_NEAR(events.back().onset_s + events.back().duration_s, rec.latency_s.back(), 1e-6);
  EXPECT_NEAR(result.totals.effective_rate_hz(), 240.0, 0.5);
}

}  // namespace
}  // namespace chaserig::experiments
