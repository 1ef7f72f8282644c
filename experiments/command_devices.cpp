// `chaserig devices`: the built-in device schemes with their options, and the devices found now.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/registry.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_devices_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("devices", "List device schemes, their options, and devices found");
  cmd->callback([] {
    for (const auto& s : acquisition::builtin_schemes()) {
      std::cout << s.scheme << ":  " << s.summary << "\n  example: " << s.example << "\n";
      for (const auto& o : s.options) {
        std::cout << "  " << acquisition::describe(o) << "\n";
      }
      const auto found = s.discover ? s.discover() : std::vector<std::string>{};
      std::cout << "  found: ";
      if (found.empty()) std::cout << "none";
      for (std::size_t i = 0; i < found.size(); ++i) std::cout << (i ? ", " : "") << found[i];
      std::cout << "\n\n";
    }
  });
}

}  // namespace chaserig::experiments
