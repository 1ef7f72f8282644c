// The subcommand registry of the chaserig program. Each command lives in its own command_NAME.cpp
// and contributes one add_NAME_command function to all_commands(); exit codes: exit_codes.hpp.
#pragma once

#include <functional>
#include <vector>

#include "experiments/exit_codes.hpp"

namespace CLI {
class App;
}

namespace chaserig::experiments {

using AddCommand = std::function<void(CLI::App&)>;
// Every command (commands.cpp): what chaserig-full runs.
const std::vector<AddCommand>& all_commands();
// The commands on files alone, which need no device, camera or window (file_commands.cpp): what
// the chaserig executable runs itself, without loading OpenCV, GLFW or the drivers.
const std::vector<AddCommand>& file_commands();

}  // namespace chaserig::experiments
