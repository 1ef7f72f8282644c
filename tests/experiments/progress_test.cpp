// The progress reporter: plain lines when not a terminal, the bar redrawn in place on one, both
// throttled by a manual clock; and `chaserig fit DATASET` under a pseudo-terminal and a pipe.
#include "experiments/progress.hpp"

#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <sstream>
#include <thread>

#include "test_support.hpp"

namespace chaserig {
namespace {

using experiments::Progress;
using experiments::ProgressOptions;

struct ManualClock {
  double now = 100.0;
};

ProgressOptions options_on(ManualClock& clock, bool terminal) {
  ProgressOptions o;
  o.terminal = terminal;
  o.width = 72;
  o.clock_s = [&clock] { return clock.now; };
  return o;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Progress, PlainLinesAtEachTenthWithCountsAndTimeLeft) {
  ManualClock clock;
  std::ostringstream out;
  {
    Progress p("fit", "sessions", out, options_on(clock, false));
    p.start(20);
    for (int i = 0; i < 20; ++i) {
      clock.now += 1.0;
      p.advance();
    }
  }
  const auto lines = lines_of(out.str());
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
  // The start, then one line per tenth crossed (every 2 of 20), the last one saying how long.
  ASSERT_EQ(lines.size(), 11u) << out.str();
  EXPECT_EQ(lines[0], "fit: 0/20 sessions (0%), --:-- left");
  EXPECT_EQ(lines[1], "fit: 2/20 sessions (10%), 0:18 left");
  EXPECT_EQ(lines[5], "fit: 10/20 sessions (50%), 0:10 left");
  EXPECT_EQ(lines[10], "fit: 20/20 sessions (100%), done in 0:20");
}

TEST(Progress, PlainLinesAlsoEveryTenSecondsOfSlowWork) {
  ManualClock clock;
  std::ostringstream out;
  Progress p("report", "subjects", out, options_on(clock, false));
  p.start(1000);
  clock.now += 11.0;
  p.advance();  // within the first tenth, but 11 s after the last line
  clock.now += 1.0;
  p.advance();  // 1 s later: nothing
  EXPECT_EQ(lines_of(out.str()).size(), 2u) << out.str();
  EXPECT_NE(out.str().find("1/1000 subjects (0%), 3:03:09 left"), std::string::npos) << out.str();
  p.finish();  // ended early: the state it ended in
  EXPECT_NE(out.str().find("2/1000 subjects (0%)"), std::string::npos) << out.str();
}

TEST(Progress, TerminalRedrawsOneLineInPlaceThrottled) {
  ManualClock clock;
  std::ostringstream out;
  Progress p("fit", "sessions", out, options_on(clock, true));
  p.start(4);
  const auto redraws = [&out] {
    const std::string text = out.str();
    return std::count(text.begin(), text.end(), '\r');
  };
  p.advance();  // same instant as start: throttled
  EXPECT_EQ(redraws(), 1);
  clock.now += 0.5;
  p.advance();
  EXPECT_EQ(redraws(), 2);
  const std::string text_so_far = out.str();
  const std::string half = text_so_far.substr(text_so_far.rfind('\r'));
  EXPECT_NE(half.find("fit  ["), std::string::npos) << half;
  EXPECT_NE(half.find("]  2/4 sessions  50%  0:01 left"), std::string::npos) << half;
  // The line fits the terminal, the bar half full.
  const auto bar_begin = half.find('[') + 1, bar_end = half.find(']');
  const std::string bar = half.substr(bar_begin, bar_end - bar_begin);
  EXPECT_EQ(std::count(bar.begin(), bar.end(), '#'), static_cast<long>(bar.size() / 2)) << bar;
  EXPECT_LE(half.find("\033[K"), 72u);
  EXPECT_EQ(out.str().find('\n'), std::string::npos);
  p.advance(2);  // the end is always drawn
  p.finish();
  const std::string text = out.str();
  EXPECT_NE(text.substr(text.rfind('\r')).find("4/4 sessions  100%  done in 0:01"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
}

TEST(Progress, WorkersMayAdvanceConcurrently) {
  ManualClock clock;
  std::ostringstream out;
  Progress p("generate", "sessions", out, options_on(clock, false));
  p.start(400);
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t)
    workers.emplace_back([&p] {
      for (int i = 0; i < 100; ++i) p.advance();
    });
  for (auto& w : workers) w.join();
  p.finish();
  EXPECT_NE(out.str().find("400/400 sessions (100%)"), std::string::npos) << out.str();
}

// The output of `command` run under a pseudo-terminal of 100 columns (what a user's terminal
// shows), and its exit code.
testing_support::CommandResult run_under_pty(const std::string& command) {
  testing_support::CommandResult r;
  int master = -1;
  winsize size{};
  size.ws_row = 24;
  size.ws_col = 100;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &size);
  if (pid < 0) return r;
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  char buf[4096];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) r.output.append(buf, n);
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Progress, FitOfADatasetShowsABarOnATerminalAndLinesOtherwise) {
  testing_support::TempDir dir("progress_fit");
  const std::string exe = CHASERIG_EXE, d = dir.path().string();
  for (const char* session : {"a", "b"}) {
    ASSERT_EQ(testing_support::run_command(exe + " run --device sim: --duration 8 --seed 3 --out " +
                                           d + " --subject 1 --session " + session)
                  .exit_code,
              0);
  }
  const auto tty = run_under_pty(exe + " fit " + d);
  ASSERT_EQ(tty.exit_code, 0) << tty.output;
  EXPECT_NE(tty.output.find("\rfit  ["), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find("2/2 sessions  100%  done in"), std::string::npos) << tty.output;

  // Through a pipe: plain lines on stderr, stdout only the written files.
  // (run_command adds its own 2>&1 after the command, so the swap goes in a subshell.)
  const auto piped = testing_support::run_command("(" + exe + " fit " + d + " 2>&1 >/dev/null)");
  ASSERT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
  EXPECT_NE(piped.output.find("fit: 0/2 sessions (0%), --:-- left\n"), std::string::npos)
      << piped.output;
  EXPECT_NE(piped.output.find("fit: 2/2 sessions (100%), done in"), std::string::npos)
      << piped.output;
  const auto stdout_only = testing_support::run_command(exe + " fit " + d, false);
  EXPECT_EQ(stdout_only.output.find("sessions"), std::string::npos) << stdout_only.output;
}

}  // namespace
}  // namespace chaserig
