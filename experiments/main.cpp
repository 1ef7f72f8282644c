// The chaserig program: one subcommand per file (command_*.cpp), registered in the list below.
// Errors from any command reach here as exceptions and leave as one line and a documented code
// (failure_for, exit_codes.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "experiments/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ChaseRig: record, calibrate and analyse hand-chasing experiments"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "chaserig 0.1.0");
  for (const auto& add : chaserig::experiments::all_commands()) add(app);
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const auto* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << "chaserig: error: unknown command '" << argv[1] << "' (commands: " << known
                << ")\n";
      return chaserig::experiments::kExitUsage;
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
    const auto failure = chaserig::experiments::failure_for(std::current_exception());
    std::cerr << "chaserig: error: " << failure.message << "\n";
    return failure.exit_code;
  }
  return chaserig::experiments::kExitOk;
}
