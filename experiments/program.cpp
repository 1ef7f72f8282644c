// The chaserig command line over a list of commands: errors from any command reach here as
// exceptions and leave as one line and a documented code (failure_for, exit_codes.hpp).
#include "experiments/program.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

namespace chaserig::experiments {

namespace {

void add_commands(CLI::App& app, const std::vector<AddCommand>& commands) {
  app.require_subcommand(1);
  app.set_version_flag("--version", "chaserig 0.1.0");
  for (const auto& add : commands) add(app);
}

constexpr const char* kDescription =
    "ChaseRig: record, calibrate and analyse hand-chasing experiments";

}  // namespace

bool names_command(std::string_view name, const std::vector<AddCommand>& commands) {
  CLI::App app{kDescription};
  add_commands(app, commands);
  for (const auto* sub : app.get_subcommands({})) {
    if (sub->get_name() == name) return true;
  }
  return false;
}

int run_program(int argc, char** argv, const std::vector<AddCommand>& commands) {
  CLI::App app{kDescription};
  add_commands(app, commands);
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const auto* sub : app.get_subcommands({})) {
      if (!known.empty()) known += ", ";
      known += sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << "chaserig: error: unknown command '" << argv[1] << "' (commands: " << known
                << ")\n";
      return kExitUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (...) {
    const auto failure = failure_for(std::current_exception());
    std::cerr << "chaserig: error: " << failure.message << "\n";
    return failure.exit_code;
  }
  return kExitOk;
}

}  // namespace chaserig::experiments
