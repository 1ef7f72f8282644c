// Crash safety: `chaserig run --realtime` killed with SIGKILL at seeded random moments keeps
// every sample up to at most 0.25 s before the kill, and `chaserig recover` closes the session
// so that it reads back and passes the BIDS validator.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/random.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A 1 s session closed normally by its recorder: sub-1/ses-1 of `dataset` (empty if it failed).
fs::path record_closed_session(const fs::path& dataset) {
  const auto r = run_command(std::string(CHASERIG_EXE) +
                             " run --device sim: --duration 1 --subject 1 --session 1 --out " +
                             dataset.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? dataset / "sub-1" / "ses-1" : fs::path();
}

TEST(CrashSafety, SigkillLosesAtMostAQuarterSecondAndRecoverCloses) {
  testing_support::TempDir dir("crash");
  Rng rng(2026);
  for (int trial = 0; trial < 3; ++trial) {
    const std::string session = testing_support::numbered("k", trial);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string out = dir.path().string();
      ::execl(CHASERIG_EXE, CHASERIG_EXE, "run", "--realtime", "--device", "sim:?rate=240", "--out",
              out.c_str(), "--subject", "01", "--session", session.c_str(), "--duration", "60",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const fs::path ses = dir.path() / "sub-01" / ("ses-" + session);
    const fs::path motion =
        ses / "motion" / ("sub-01_ses-" + session + "_task-chase_tracksys-sim_motion.tsv");
    // Wait (bounded) until recording has begun: start-up time on a loaded machine is not what
    // is tested. Then the moment of the kill is what is random; nothing is asserted about time.
    for (int i = 0; i < 3000 && !fs::exists(motion); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(rng.uniform_int(300, 1500)));
    const double killed_at = unix_now_s();
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_TRUE(fs::exists(motion)) << "recording had not begun within 30 s";
    const auto events_json = ses / "motion" / ("sub-01_ses-" + session + "_task-chase_events.json");
    const auto events_tsv = ses / "motion" / ("sub-01_ses-" + session + "_task-chase_events.tsv");
    const double started_at =
        read_json_file(events_json)["ChaseRig"]["StartedAtUnix_s"].get<double>();

    const auto r = run_command(std::string(CHASERIG_EXE) + " recover " + ses.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto rec = acquisition::read_motion(motion);
    ASSERT_FALSE(rec.latency_s.empty());
    EXPECT_GE(rec.latency_s.back(), killed_at - started_at - 0.25)
        << "trial " << trial << ": lost more than 0.25 s of samples";
    // Every sample up to the last one is there, at the device's rate.
    EXPECT_NEAR(static_cast<double>(rec.latency_s.size()), rec.latency_s.back() * 240.0 + 1, 1.0);
    const auto sidecar = read_json_file(events_json);
    EXPECT_TRUE(sidecar["ChaseRig"].contains("Interruption"));
    // The ground truth streamed until the kill is assembled from its parts: the targets the
    // subject saw, in the events' order. Its event row is written before a target is handed to
    // the acquisition thread, so the one shown in the moment before the kill may be missing.
    const fs::path truth = dir.path() / "derivatives" / "chaserig-sim" / "sub-01" /
                           ("ses-" + session) /
                           ("sub-01_ses-" + session + "_task-chase_truth.json");
    EXPECT_NE(r.output.find("truth"), std::string::npos) << r.output;
    const auto truth_json = read_json_file(truth);
    const auto events = acquisition::read_events(events_tsv);
    const auto& seen = truth_json["targets"];
    ASSERT_LE(seen.size(), events.size()) << "trial " << trial;
    EXPECT_LE(events.size() - seen.size(), 1U) << "trial " << trial;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_EQ(seen[i]["index"].get<int>(), events[i].index) << "trial " << trial;
      EXPECT_NEAR(seen[i]["onset"].get<double>(), events[i].onset_s, 1e-6) << "trial " << trial;
    }
    if (rec.latency_s.back() > 0.5) {
      EXPECT_FALSE(truth_json["reaches"].empty());
    }
    EXPECT_FALSE(fs::exists(truth.string() + ".head.part"));
    const auto again = run_command(std::string(CHASERIG_EXE) + " recover " + ses.string());
    EXPECT_NE(again.output.find("already recovered"), std::string::npos) << again.output;
  }
  const auto errors = testing_support::bids_validator_errors(dir.path());
  EXPECT_TRUE(errors.empty()) << errors.dump();
}

TEST(CrashSafety, RecoverTellsAClosedSessionFromARecoveredOne) {
  testing_support::TempDir dir("recover_states");
  const std::string exe = CHASERIG_EXE;
  const auto session = record_closed_session(dir.path());
  ASSERT_FALSE(session.empty());
  auto r = run_command(exe + " recover " + session.string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("closed normally by the recorder"), std::string::npos) << r.output;
  // As a killed recorder leaves it: the stop reason still says the recording is in progress.
  const auto events_json = session / "motion" / "sub-1_ses-1_task-chase_events.json";
  auto sidecar = chaserig::read_json_file(events_json);
  sidecar["ChaseRig"]["StopReason"] = "recording (interrupted if this remains)";
  chaserig::write_json_atomically(events_json, sidecar);
  r = run_command(exe + " recover " + session.string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("recovered "), std::string::npos) << r.output;
  r = run_command(exe + " recover " + session.string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("already recovered (at 20"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("closed normally"), std::string::npos) << r.output;
}

TEST(CrashSafety, RecoverRefusesWhatIsNotASession) {
  testing_support::TempDir dir("recover_bad");
  const auto r = run_command(std::string(CHASERIG_EXE) + " recover " + dir.path().string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("not a session folder"), std::string::npos) << r.output;
}

TEST(CrashSafety, RecoverNamesASidecarThatIsNotAnObject) {
  testing_support::TempDir dir("recover_sidecar");
  const std::string exe = CHASERIG_EXE;
  const auto session = record_closed_session(dir.path());
  ASSERT_FALSE(session.empty());
  const auto events_json = session / "motion" / "sub-1_ses-1_task-chase_events.json";
  std::ofstream(events_json) << "[1, 2]";
  auto r = run_command(exe + " recover " + session.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("_events.json: expected a JSON object"), std::string::npos) << r.output;
  std::ofstream(events_json) << R"({"ChaseRig": "interrupted"})";
  r = run_command(exe + " recover " + session.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("field 'ChaseRig' must be an object"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace chaserig
