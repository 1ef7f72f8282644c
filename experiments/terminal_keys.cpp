// termios raw mode for the operator's keys; the saved settings are restored by the destructor
// and, should the process leave through exit() or a fatal signal's default path, by atexit.
#include "experiments/terminal_keys.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>

namespace chaserig::experiments {

namespace {

termios saved_settings{};
bool settings_saved = false;

void restore_terminal() {
  if (settings_saved) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_settings);
}

}  // namespace

TerminalKeys::TerminalKeys() {
  if (!::isatty(STDIN_FILENO) || ::tcgetattr(STDIN_FILENO, &saved_settings) != 0) return;
  static const bool registered = std::atexit(restore_terminal) == 0;
  (void)registered;
  settings_saved = true;
  termios raw = saved_settings;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));  // ISIG kept: Ctrl-C still stops
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  raw_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
}

TerminalKeys::~TerminalKeys() {
  if (!raw_) return;
  restore_terminal();
  settings_saved = false;
}

std::optional<char> TerminalKeys::poll() {
  if (!raw_) return std::nullopt;
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0) return std::nullopt;
  char c = 0;
  if (::read(STDIN_FILENO, &c, 1) != 1) return std::nullopt;
  return c;
}

}  // namespace chaserig::experiments
