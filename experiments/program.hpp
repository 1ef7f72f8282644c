// The chaserig command line over a list of commands: parse, run, and turn any error into one line
// and its exit code. Both executables (chaserig and chaserig-full) are this over their own list.
#pragma once

#include <string_view>
#include <vector>

#include "experiments/commands.hpp"

namespace chaserig::experiments {

// Runs the command argv[1] names, out of `commands`; returns the process's exit code.
int run_program(int argc, char** argv, const std::vector<AddCommand>& commands);

// Whether `name` is the name of one of `commands`.
bool names_command(std::string_view name, const std::vector<AddCommand>& commands);

}  // namespace chaserig::experiments
