// The experiment loop end to end on the manual clock: a sim session, its ground truth, the
// replay round trip giving the same samples, and the official BIDS validator on the dataset.
#include <gtest/gtest.h>

#include <cstdlib>

#include "acquisition/dataset/session_reader.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;

RunRequest sim_request(const fs::path& dataset, const std::string& session) {
  RunRequest r;
  r.device_uri = "sim:?rate=240&noise_mm=0.5&dropout=0.002";
  r.dataset = dataset;
  r.subject = "01";
  r.session = session;
  r.duration_s = 20.0;
  r.seed = 11;
  return r;
}

TEST(RunSession, RecordsASimSessionWithGroundTruth) {
  testing_support::TempDir dir("run_sim");
  const RunResult r = run_session(sim_request(dir.path(), "a"));
  EXPECT_EQ(r.stop_reason, "duration reached");
  EXPECT_EQ(r.totals.samples, 4800u);
  EXPECT_GT(r.totals.invalid, 0u);
  const auto rec = acquisition::read_motion(r.paths.motion_tsv());
  EXPECT_EQ(rec.latency_s.size(), 4800u);
  EXPECT_LT(rec.latency_s.back(), 20.0);
  const auto events = acquisition::read_events(r.paths.events_tsv());
  ASSERT_GT(events.size(), 10u);
  EXPECT_NEAR(events.back().onset_s + events.back().duration_s, 20.0, 1e-6);
  ASSERT_TRUE(r.truth.has_value());
  const auto truth = read_json_file(*r.truth);
  ASSERT_GT(truth["reaches"].size(), 5u);
  const auto& reach = truth["reaches"][0];
  for (const char* key : {"onset", "duration", "start", "displacement", "target"}) {
    EXPECT_TRUE(reach.contains(key)) << key;
  }
  // The first reach serves a shown target and starts one reaction time after it.
  const int target = reach["target"];
  EXPECT_NEAR(reach["onset"].get<double>(),
              events[static_cast<std::size_t>(target)].onset_s + 0.155, 1e-6);
}

TEST(RunSession, SameSeedSameSession) {
  testing_support::TempDir dir("run_seed");
  const RunResult a = run_session(sim_request(dir.path(), "a"));
  const RunResult b = run_session(sim_request(dir.path(), "b"));
  EXPECT_EQ(read_text_file(a.paths.motion_tsv()), read_text_file(b.paths.motion_tsv()));
  auto c_req = sim_request(dir.path(), "c");
  c_req.seed = 12;
  const RunResult c = run_session(c_req);
  EXPECT_NE(read_text_file(a.paths.motion_tsv()), read_text_file(c.paths.motion_tsv()));
}

TEST(RunSession, ReplayOfARecordingGivesTheSameSamplesAndEvents) {
  testing_support::TempDir dir("run_replay");
  const RunResult original = run_session(sim_request(dir.path(), "orig"));
  RunRequest replay;
  replay.device_uri = "replay:" + original.paths.motion_tsv().string();
  replay.dataset = dir.path();
  replay.subject = "01";
  replay.session = "replay";
  const RunResult again = run_session(replay);
  EXPECT_EQ(again.stop_reason, "end of stream");
  EXPECT_EQ(again.paths.tracksys, "sim");
  EXPECT_EQ(read_text_file(original.paths.motion_tsv()), read_text_file(again.paths.motion_tsv()));
  EXPECT_EQ(read_text_file(original.paths.events_tsv()), read_text_file(again.paths.events_tsv()));
}

TEST(RunSession, CalibrationMapsSamplesIntoTheScreenFrame) {
  testing_support::TempDir dir("run_calib");
  calibration::CalibrationFile calib;
  calib.kind = "points";
  calib.T_screen_from_capture(0, 3) = 0.1;  // capture frame 10 cm left of the screen frame
  calib.T_screen_from_capture(2, 3) = -0.02;
  calib.rms_mm = 1.0;
  calib.residuals_mm = {1.0, 1.0, 1.0};
  calib.created = calibration::utc_now_iso8601();
  calib.device = "test";
  const auto file = dir.path() / "calib.json";
  calibration::write_calibration(file.string(), calib);
  auto plain = sim_request(dir.path(), "plain");
  auto mapped = sim_request(dir.path(), "mapped");
  mapped.calibration_file = file;
  const auto a = acquisition::read_motion(run_session(plain).paths.motion_tsv());
  const auto b = acquisition::read_motion(run_session(mapped).paths.motion_tsv());
  ASSERT_EQ(a.latency_s.size(), b.latency_s.size());
  for (std::size_t i = 0; i < a.latency_s.size(); i += 97) {
    if (!a.valid[i]) continue;
    EXPECT_NEAR(b.finger_m[i][0], a.finger_m[i][0] + 0.1, 1e-6);
    EXPECT_NEAR(b.finger_m[i][1], a.finger_m[i][1], 1e-6);
    EXPECT_NEAR(b.finger_m[i][2], a.finger_m[i][2] - 0.02, 1e-6);
  }
  // The uncalibrated positions are kept as channels, and the transform in _events.json.
  ASSERT_TRUE(b.extra_channels.capture_position);
  for (std::size_t i = 0; i < a.latency_s.size(); i += 97) {
    if (!a.valid[i]) continue;
    EXPECT_NEAR(b.extra.at("capture_x")[i], a.finger_m[i][0], 1e-6);
    EXPECT_NEAR(b.extra.at("capture_z")[i], a.finger_m[i][2], 1e-6);
  }
  EXPECT_EQ(b.position_frame, acquisition::PositionFrame::Screen);
  const auto sidecar = chaserig::read_json_file(b.paths.events_json());
  EXPECT_DOUBLE_EQ(sidecar["ChaseRig"]["Calibration"]["T_screen_from_capture"][0][3], 0.1);
  EXPECT_EQ(sidecar["ChaseRig"]["PositionFrame"], "screen");
}

TEST(RunSession, EachSessionStatesItsFrameTruthfully) {
  testing_support::TempDir dir("run_frames");
  auto screen = sim_request(dir.path(), "screen");
  auto tracker = sim_request(dir.path(), "tracker");
  tracker.device_uri = "sim:?frame_x_mm=300&frame_rz_deg=35";
  const auto a = acquisition::read_motion(run_session(screen).paths.motion_tsv());
  const auto b = acquisition::read_motion(run_session(tracker).paths.motion_tsv());
  EXPECT_EQ(a.position_frame, acquisition::PositionFrame::Screen);
  EXPECT_EQ(b.position_frame, acquisition::PositionFrame::Capture);
  const std::string description = b.sidecar["TaskDescription"];
  EXPECT_EQ(description.find("in the screen frame"), std::string::npos) << description;
  EXPECT_NE(description.find("device's own frame"), std::string::npos) << description;
  EXPECT_NE(a.sidecar["TaskDescription"].get<std::string>().find("in the screen frame"),
            std::string::npos);
}

// FNV-1a, 64 bits: a digest that is the same under every compiler and standard library.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

TEST(RunSession, ASeedGivesTheSameBytesUnderEveryCompiler) {
  // The suite runs under gcc (libstdc++) and, for the sanitizers, clang: both must record these
  // exact files for this seed, so a recorded Seed reproduces a session anywhere.
  testing_support::TempDir dir("run_digest");
  auto req = sim_request(dir.path(), "digest");
  req.duration_s = 5.0;
  req.seed = 2026;
  const RunResult r = run_session(req);
  const std::string motion = chaserig::read_text_file(r.paths.motion_tsv());
  const std::string events = chaserig::read_text_file(r.paths.events_tsv());
  EXPECT_EQ(fnv1a(motion), 16267230570959124539ull) << motion.substr(0, 200);
  EXPECT_EQ(fnv1a(events), 5071922293219800850ull) << events;
}

TEST(RunSession, JumpsSetTheNumberOfTargetsAndSaySo) {
  testing_support::TempDir dir("run_jumps");
  auto req = sim_request(dir.path(), "j");
  req.duration_s.reset();
  req.jumps = 12;
  const RunResult r = run_session(req);
  EXPECT_EQ(r.totals.events, 12u);
  EXPECT_EQ(r.stop_reason, "all 12 targets shown");
}

TEST(RunSession, BidsValidatorReportsNoErrorsOnDemoDataset) {
  testing_support::TempDir dir("run_bids");
  auto req = sim_request(dir.path(), "01");
  req.duration_s = 60.0;
  run_session(req);
  const auto errors = testing_support::bids_validator_errors(dir.path());
  EXPECT_TRUE(errors.empty()) << errors.dump();
}

}  // namespace
}  // namespace chaserig::experiments
