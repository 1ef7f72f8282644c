// Output that cannot be written: the run refuses to start, or, when the disk fills mid-session
// (a file size limit stands in for a full disk), stops cleanly with everything so far readable.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "acquisition/dataset/session_reader.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

using testing_support::run_command;

TEST(DiskFull, UnwritableOutputRefusesToStart) {
  const auto r = run_command(std::string(CHASERIG_EXE) +
                             " run --device sim: --duration 1 --out /proc/chaserig --subject 1 "
                             "--session a");
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("/proc/chaserig"), std::string::npos) << r.output;
}

TEST(DiskFull, FullDiskStopsCleanlyAndKeepsWhatWasWritten) {
  testing_support::TempDir dir("disk_full");
  const std::string out = dir.path().string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit limit{200'000, 200'000};  // bytes per file
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG, as on ENOSPC
    ::execl(CHASERIG_EXE, CHASERIG_EXE, "run", "--device", "sim:", "--duration", "600", "--out",
            out.c_str(), "--subject", "01", "--session", "a", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
  const auto motion =
      dir.path() / "sub-01/ses-a/motion/sub-01_ses-a_task-chase_tracksys-sim_motion.tsv";
  const auto rec = acquisition::read_motion(motion);
  EXPECT_GT(rec.latency_s.size(), 3000u);  // ~200 kB of rows reached the disk
  EXPECT_LT(rec.latency_s.back(), 600.0);
}

}  // namespace
}  // namespace chaserig
