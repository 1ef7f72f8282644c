// `chaserig recover SESSION_DIR`: close a session whose recording was interrupted.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_recovery.hpp"
#include "acquisition/sim/sim_truth.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {

void add_recover_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("recover", "Close an interrupted session (the sub-ID/ses-ID folder)");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("SESSION_DIR", *dir, "The sub-ID/ses-ID folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    const auto r = acquisition::recover_session(*dir);
    // A killed simulation leaves its ground truth in parts: what reached the disk is kept.
    const auto paths = acquisition::paths_from_motion_tsv(r.motion_files.front());
    if (acquisition::finish_sim_truth(paths)) {
      std::cout << "truth     " << paths.sim_truth_json().string()
                << " (reaches planned and targets seen before the interruption)\n";
    }
    if (r.state == acquisition::SessionState::ClosedNormally) {
      std::cout << *dir << ": session was closed normally by the recorder; nothing to recover\n";
      return;
    }
    if (r.state == acquisition::SessionState::AlreadyRecovered) {
      std::cout << *dir << ": session was already recovered"
                << (r.recovered_at.empty() ? "" : " (at " + r.recovered_at + ")")
                << "; nothing to recover\n";
      return;
    }
    std::cout << "recovered " << *dir << ": " << r.samples << " samples up to " << r.last_latency_s
              << " s, " << r.events << " events, " << r.truncated_bytes
              << " bytes of a torn last row cut\n";
  });
}

}  // namespace chaserig::experiments
