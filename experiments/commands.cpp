// The one explicit list of chaserig subcommands; adding a command is one file and one line here
// (and one in file_commands.cpp if it needs no device, camera or window, so it starts fast).
#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_run_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_devices_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_model_command(CLI::App& app);
void add_recover_command(CLI::App& app);
void add_retrack_command(CLI::App& app);
void add_version_command(CLI::App& app);
void add_board_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_pattern_command(CLI::App& app);
void add_character_command(CLI::App& app);
void add_camera_latency_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_export_command(CLI::App& app);

const std::vector<AddCommand>& all_commands() {
  static const std::vector<AddCommand> commands = {
      // clang-format off
      add_run_command,
      add_demo_command,
      add_devices_command,
      add_import_command,
      add_fit_command,
      add_model_command,
      add_recover_command,
      add_retrack_command,
      add_board_command,
      add_calibrate_command,
      add_pattern_command,
      add_character_command,
      add_camera_latency_command,
      add_report_command,
      add_generate_command,
      add_compare_command,
      add_export_command,
      add_version_command,
      // clang-format on
  };
  return commands;
}

}  // namespace chaserig::experiments
