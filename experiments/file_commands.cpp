// The commands that work on files alone (no device, camera or window), which the chaserig
// executable runs itself; a command listed here must not reach OpenCV, GLFW or the registry.
#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_fit_command(CLI::App& app);
void add_model_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_version_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_export_command(CLI::App& app);

const std::vector<AddCommand>& file_commands() {
  static const std::vector<AddCommand> commands = {
      // clang-format off
      add_import_command,
      add_fit_command,
      add_model_command,
      add_compare_command,
      add_export_command,
      add_version_command,
      // clang-format on
  };
  return commands;
}

}  // namespace chaserig::experiments
