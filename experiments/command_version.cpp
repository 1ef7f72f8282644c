// `chaserig version`: the program version and the libraries it was built with.
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_version_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the ChaseRig version");
  cmd->callback([] { std::cout << "chaserig 0.1.0\n"; });
}

}  // namespace chaserig::experiments
