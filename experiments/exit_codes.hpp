// The chaserig program's exit codes (documented in README) and the one path to a non-zero one:
// a command throws, and failure_for() turns whatever reached main into its code and message.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace chaserig::experiments {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the command ran but its result is refused (bad fit...)
inline constexpr int kExitUsage = 2;     // unknown option, malformed value
inline constexpr int kExitInput = 3;     // unreadable or malformed input file, unknown device
inline constexpr int kExitDevice = 4;    // a device failed while recording
inline constexpr int kExitOutput = 5;    // output cannot be written
inline constexpr int kExitInternal = 6;  // out of memory or a bug: not the user's input

// How a command reports a non-zero result: thrown after writing whatever result it keeps (a
// refused calibration's file, a session ended by its device), with the code to exit with.
class CommandFailed : public std::runtime_error {
 public:
  CommandFailed(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  int exit_code() const { return code_; }

 private:
  int code_;
};

struct Failure {
  int exit_code;
  std::string message;  // one line, without the "chaserig: error: " prefix
};

// The exit code and message for an exception that ended a command: by its kind, never by its
// text. Takes what std::current_exception() gives, so main and in-process tests map alike.
Failure failure_for(std::exception_ptr error);

}  // namespace chaserig::experiments
