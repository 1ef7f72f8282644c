// Xvfb writes the display number it chose to the pipe once it accepts connections, so there is
// no polling and no guessing of free numbers; PR_SET_PDEATHSIG stops it with a crashed test.
#include "tests/stimulus/xvfb_display.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace chaserig::testing {

void XvfbDisplay::SetUp() {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  pid_ = fork();
  ASSERT_GE(pid_, 0);
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    close(fds[0]);
    const std::string fd = std::to_string(fds[1]);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten",
           "tcp", "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string number;
  char c;
  while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
  close(fds[0]);
  ASSERT_FALSE(number.empty()) << "Xvfb did not start (is it installed? scripts/setup)";
  setenv("DISPLAY", (":" + number).c_str(), 1);
}

void XvfbDisplay::TearDown() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

}  // namespace chaserig::testing
