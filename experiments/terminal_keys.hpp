// The operator's keys on the terminal while a study runs: stdin in raw mode (no echo, no line
// buffering, Ctrl-C still a signal) for as long as this object lives, restored on every exit.
#pragma once

#include <optional>

namespace chaserig::experiments {

class TerminalKeys {
 public:
  // Raw mode only when stdin is a terminal; otherwise there are no keys (poll() is empty).
  TerminalKeys();
  ~TerminalKeys();
  TerminalKeys(const TerminalKeys&) = delete;
  TerminalKeys& operator=(const TerminalKeys&) = delete;

  bool available() const { return raw_; }
  // A key pressed since the last call, without waiting.
  std::optional<char> poll();

 private:
  bool raw_ = false;
};

}  // namespace chaserig::experiments
