// The subcommand registry of the chaserig program and its exit codes. Each command lives in its
// own command_NAME.cpp and contributes one add_NAME_command function to all_commands().
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace chaserig::experiments {

// Exit codes, documented in README.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the command ran but its result is refused (bad fit...)
inline constexpr int kExitUsage = 2;    // unknown option, malformed value
inline constexpr int kExitInput = 3;    // unreadable or malformed input file, unknown device
inline constexpr int kExitDevice = 4;   // a device failed while recording
inline constexpr int kExitOutput = 5;   // output cannot be written

// Thrown by a command for an error with a specific exit code.
class CommandFailed : public std::runtime_error {
 public:
  CommandFailed(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  int exit_code() const { return code_; }

 private:
  int code_;
};

// A command's callback may set a non-zero result without throwing (e.g. a refused calibration).
void set_exit_code(int code);
int exit_code();

using AddCommand = std::function<void(CLI::App&)>;
const std::vector<AddCommand>& all_commands();

}  // namespace chaserig::experiments
