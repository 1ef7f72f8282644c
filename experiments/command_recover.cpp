// `chaserig recover SESSION_DIR`: close a session whose recording was interrupted.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_recovery.hpp"
#include "acquisition/registry.hpp"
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
    // A driver may have left files of its own in parts (the simulator's ground truth): what
    // reached the disk is kept.
    for (const auto& motion : r.motion_files) {
      const auto paths = acquisition::paths_from_motion_tsv(motion);
      for (const auto& scheme : acquisition::builtin_schemes()) {
        if (!scheme.recover) continue;
        for (const auto& file : scheme.recover(paths)) {
          std::cout << "truth     " << file.string() << " (completed from what reached the disk)\n";
        }
      }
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
