// `chaserig run --protocol` end to end through sim: and the headless presenter: the files,
// labels, runs and block columns of a study; a SIGKILL in block 2 then --resume; a two-subject
// dataset through the BIDS validator; the console under a pseudo terminal; bad input refused
// before anything is recorded and existing sessions never overwritten.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/delimited_text.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

// Three blocks: practice, a break, the main task; three task runs in all with "main2".
constexpr const char* kProtocol = R"(device = "sim:?rate=120"
[[block]]
name = "warmup"
practice = true
jumps = 6
seed = 11
[[block]]
name = "rest"
kind = "break"
message = "Rest"
min_s = 0
[[block]]
name = "main"
duration_s = 8
seed = 12
[[block]]
name = "main2"
jumps = 9
)";

fs::path write_protocol(const fs::path& dir, const std::string& text = kProtocol) {
  const fs::path p = dir / "study.toml";
  std::ofstream(p) << text;
  return p;
}

std::string study_command(const fs::path& protocol, const fs::path& dataset,
                          const std::string& subject, const std::string& extra = "") {
  return std::string(CHASERIG_EXE) + " run --presenter headless --protocol " + protocol.string() +
         " --out " + dataset.string() + " --subject " + subject +
         " --age 31 --sex F --handedness right " + extra + " </dev/null";
}

fs::path motion_of(const fs::path& dataset, const std::string& sub, const std::string& ses,
                   int run) {
  return dataset / ("sub-" + sub) / ("ses-" + ses) / "motion" /
         ("sub-" + sub + "_ses-" + ses + "_task-chase_tracksys-sim_run-" + std::to_string(run) +
          "_motion.tsv");
}

nlohmann::json rig_of(const fs::path& motion) {
  return read_json_file(acquisition::paths_from_motion_tsv(motion).events_json())["ChaseRig"];
}

std::vector<std::vector<std::string>> tsv_rows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : read_lines(file).lines) {
    if (!line.empty()) rows.push_back(split_fields(line, Delimiter::kTab));
  }
  return rows;
}

TEST(Study, ThreeBlocksGiveRunsWithBlockAndTrialColumns) {
  testing_support::TempDir dir("study_files");
  const fs::path protocol = write_protocol(dir.path());
  const fs::path ds = dir.path() / "ds";
  const auto r = run_command(study_command(protocol, ds, "01"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("summary   sub-01/ses-01"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("T_reach"), std::string::npos) << r.output;

  const struct {
    int run;
    const char* block;
    const char* practice;
    std::size_t targets;  // 0: not fixed
  } runs[] = {{1, "warmup", "1", 6}, {2, "main", "0", 0}, {3, "main2", "0", 9}};
  for (const auto& x : runs) {
    const fs::path motion = motion_of(ds, "01", "01", x.run);
    ASSERT_TRUE(fs::exists(motion)) << motion;
    const auto events = tsv_rows(acquisition::paths_from_motion_tsv(motion).events_tsv());
    ASSERT_GE(events.size(), 2u);
    const auto& h = events[0];
    ASSERT_EQ(h.size(), 11u);
    EXPECT_EQ(h[8], "block");
    EXPECT_EQ(h[9], "trial");
    EXPECT_EQ(h[10], "practice");
    if (x.targets) {
      EXPECT_EQ(events.size() - 1, x.targets);
    }
    for (std::size_t i = 1; i < events.size(); ++i) {
      EXPECT_EQ(events[i][8], x.block);
      EXPECT_EQ(events[i][9], std::to_string(i));
      EXPECT_EQ(events[i][10], x.practice);
    }
    const auto rig = rig_of(motion);
    EXPECT_EQ(rig["Block"]["Name"], x.block);
    EXPECT_EQ(rig["Block"]["ForAnalysis"], x.run != 1);
    EXPECT_EQ(rig["Block"]["Run"], x.run);
  }
  EXPECT_FALSE(fs::exists(motion_of(ds, "01", "01", 4)));
  // The fixed seed is used; the fresh one is recorded in the resolved protocol.
  EXPECT_EQ(rig_of(motion_of(ds, "01", "01", 2))["Seed"], 12);
  const auto main2_seed = rig_of(motion_of(ds, "01", "01", 3))["Seed"].get<std::uint64_t>();
  const std::string resolved =
      read_text_file(ds / "code" / "chaserig" / "sub-01_ses-01_protocol-resolved.toml");
  EXPECT_NE(resolved.find("seed = " + std::to_string(main2_seed)), std::string::npos) << resolved;
  EXPECT_EQ(read_text_file(ds / "code" / "chaserig" / "sub-01_ses-01_protocol.toml"), kProtocol);

  const auto scans = tsv_rows(ds / "sub-01" / "ses-01" / "sub-01_ses-01_scans.tsv");
  ASSERT_EQ(scans.size(), 4u);
  EXPECT_EQ(scans[0], (std::vector<std::string>{"filename", "acq_time"}));
  EXPECT_EQ(scans[1][0], "motion/sub-01_ses-01_task-chase_tracksys-sim_run-1_motion.tsv");
  EXPECT_EQ(scans[3][1].size(), 19u);  // YYYY-MM-DDThh:mm:ss
  const auto participants = tsv_rows(ds / "participants.tsv");
  ASSERT_EQ(participants.size(), 2u);
  EXPECT_EQ(participants[0],
            (std::vector<std::string>{"participant_id", "age", "sex", "handedness"}));
  EXPECT_EQ(participants[1], (std::vector<std::string>{"sub-01", "31", "female", "right"}));
  EXPECT_TRUE(fs::exists(ds / "participants.json"));
  EXPECT_TRUE(
      fs::exists(ds / "derivatives" / "chaserig-fit" / "sub-01" / "sub-01_task-chase_model.json"));

  // The same command again: the next free session, nothing of ses-01 touched.
  const std::string before = read_text_file(motion_of(ds, "01", "01", 2));
  const auto again = run_command(study_command(protocol, ds, "01"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::exists(motion_of(ds, "01", "02", 3)));
  EXPECT_EQ(read_text_file(motion_of(ds, "01", "01", 2)), before);
  // An existing label given explicitly is refused (exit 5) and left alone.
  const auto refused = run_command(study_command(protocol, ds, "01", "--session 01"));
  EXPECT_EQ(refused.exit_code, 5) << refused.output;
  EXPECT_NE(refused.output.find("never overwritten"), std::string::npos) << refused.output;
  EXPECT_EQ(read_text_file(motion_of(ds, "01", "01", 2)), before);
}

TEST(Study, KilledInBlockTwoThenResumeCompletesIt) {
  testing_support::TempDir dir("study_resume");
  // Block 2 is long enough (as fast as the machine goes) to be killed while it records.
  const fs::path protocol = write_protocol(dir.path(), R"(device = "sim:?rate=120"
[[block]]
name = "first"
jumps = 5
seed = 1
[[block]]
name = "second"
duration_s = 20000
seed = 2
[[block]]
name = "third"
jumps = 5
seed = 3
)");
  const fs::path ds = dir.path() / "ds";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(CHASERIG_EXE, CHASERIG_EXE, "run", "--presenter", "headless", "--protocol",
            protocol.c_str(), "--out", ds.c_str(), "--subject", "01", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill once block 2 has samples on disk (bounded wait: start-up time is not what is tested).
  const fs::path second = motion_of(ds, "01", "01", 2);
  for (int i = 0; i < 3000 && !(fs::exists(second) && fs::file_size(second) > 10000); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
  ASSERT_TRUE(fs::exists(second));
  const std::string first_motion = read_text_file(motion_of(ds, "01", "01", 1));

  // Resumed with the short block 2 a fresh run of the same protocol would have: the session's
  // own resolved protocol is what runs, so block 2 is as long as before; give it a short one.
  const fs::path resolved = ds / "code" / "chaserig" / "sub-01_ses-01_protocol-resolved.toml";
  std::string text = read_text_file(resolved);
  text.replace(text.find("duration_s = 20000"), 18, "duration_s = 3");
  std::ofstream(resolved) << text;
  const auto r = run_command(study_command(protocol, ds, "01", "--resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("recovered run 2"), std::string::npos) << r.output;

  // Block 1 intact, block 2's killed run kept and marked, re-run as run 3, block 3 as run 4.
  EXPECT_EQ(read_text_file(motion_of(ds, "01", "01", 1)), first_motion);
  EXPECT_FALSE(rig_of(motion_of(ds, "01", "01", 1)).contains("Interruption"));
  const auto killed = rig_of(second);
  EXPECT_TRUE(killed.contains("Interruption"));
  EXPECT_EQ(killed["Block"]["Name"], "second");
  EXPECT_GT(acquisition::read_motion(second).latency_s.size(), 100u);
  EXPECT_EQ(rig_of(motion_of(ds, "01", "01", 3))["Block"]["Name"], "second");
  EXPECT_EQ(rig_of(motion_of(ds, "01", "01", 3))["StopReason"], "duration reached");
  EXPECT_EQ(rig_of(motion_of(ds, "01", "01", 4))["Block"]["Name"], "third");
  EXPECT_FALSE(fs::exists(motion_of(ds, "01", "01", 5)));
  const auto scans = tsv_rows(ds / "sub-01" / "ses-01" / "sub-01_ses-01_scans.tsv");
  ASSERT_EQ(scans.size(), 5u);  // header + runs 1 to 4
  EXPECT_EQ(scans[2][0], "motion/sub-01_ses-01_task-chase_tracksys-sim_run-2_motion.tsv");
  // Nothing left to resume.
  const auto again = run_command(study_command(protocol, ds, "01", "--resume"));
  EXPECT_EQ(again.exit_code, 3) << again.output;
  EXPECT_NE(again.output.find("nothing to resume"), std::string::npos) << again.output;
}

TEST(Study, TwoSubjectsPassTheBidsValidator) {
  testing_support::TempDir dir("study_bids");
  const fs::path protocol = write_protocol(dir.path());
  const fs::path ds = dir.path() / "ds";
  for (const char* sub : {"01", "02"}) {
    const auto r = run_command(study_command(protocol, ds, sub));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto errors = testing_support::bids_validator_errors(ds);
  EXPECT_TRUE(errors.empty()) << errors.dump(2);
}

TEST(Study, ConsoleUnderAPseudoTerminalRedrawsTheProgressLine) {
  testing_support::TempDir dir("study_pty");
  const fs::path protocol = write_protocol(dir.path(), R"(device = "sim:?rate=120"
[[block]]
name = "only"
duration_s = 3
seed = 4
)");
  const fs::path ds = dir.path() / "ds";
  // script(1) gives the command a terminal for stdin, stdout and stderr.
  const std::string inner = std::string(CHASERIG_EXE) + " run --presenter headless --protocol " +
                            protocol.string() + " --out " + ds.string() +
                            " --subject 01 --age 20 --sex M --handedness L";
  const auto r = run_command("script -qfec '" + inner + "' /dev/null </dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\r\033[Konly"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("s left"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("120.0 Hz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("keys: p pause"), std::string::npos) << r.output;
  // Without a terminal: plain lines, no redraw codes.
  const auto plain =
      run_command(std::string(CHASERIG_EXE) + " run --presenter headless --protocol " +
                  protocol.string() + " --out " + ds.string() + " --subject 02 </dev/null");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain.output.find('\r'), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("only     3.0 s left"), std::string::npos) << plain.output;
}

TEST(Study, BadProtocolRecordsNothing) {
  testing_support::TempDir dir("study_bad");
  const fs::path protocol =
      write_protocol(dir.path(), "device = \"sim:\"\n[[block]]\nduration_s = -1\n");
  const fs::path ds = dir.path() / "ds";
  const auto r = run_command(study_command(protocol, ds, "01"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(protocol.string() + ":3: key 'block[1].duration_s'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(ds));
}

}  // namespace
}  // namespace chaserig
