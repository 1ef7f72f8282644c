// `chaserig compare SESSION_A SESSION_B [--json OUT]`: how alike two sessions are (KS per
// feature, path distance under one schedule), e.g. a recording and its reproduction.
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/commands.hpp"
#include "experiments/session_compare.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Compare two sessions: KS test per feature, and path distance on one schedule");
  struct Args {
    std::string a, b, json;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("SESSION_A", args->a, "A _motion.tsv or a session folder holding one")
      ->required();
  cmd->add_option("SESSION_B", args->b, "The other session")->required();
  cmd->add_option("--json", args->json, "Also write the comparison as JSON here");
  cmd->callback([args] {
    const SessionComparison c = compare_sessions(args->a, args->b);
    if (!args->json.empty()) write_json_atomically(args->json, comparison_to_json(c));
    print_comparison(c, std::cout);
  });
}

}  // namespace chaserig::experiments
