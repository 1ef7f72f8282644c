// Closing a session whose recording was interrupted (killed, power cut): the torn last row is
// cut, the sidecars get the measured totals and a note of the interruption, event durations end
// at the last sample. The result reads, validates and fits like any session.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"

namespace chaserig::acquisition {

// What recover_session found: only an interrupted session is changed.
enum class SessionState { Interrupted, ClosedNormally, AlreadyRecovered };

struct RecoveryReport {
  SessionState state = SessionState::Interrupted;  // as found; Interrupted: now recovered
  std::string recovered_at;  // AlreadyRecovered: when the earlier recover ran (UTC, ISO 8601)
  std::vector<std::filesystem::path> motion_files;
  std::size_t samples = 0;
  double last_latency_s = 0.0;
  std::size_t truncated_bytes = 0;
  std::size_t events = 0;
};

// `session_dir` is the sub-ID/ses-ID folder. Throws InputError naming what is missing. A session
// it recovers is marked so (ChaseRig.Interruption.RecoveredAt in _events.json).
// A study's session is recovered run by run: the report sums the interrupted runs.
RecoveryReport recover_session(const std::filesystem::path& session_dir);
// One recording of a session (a study's run: `paths.run`), the same way.
RecoveryReport recover_recording(const SessionPaths& paths);

}  // namespace chaserig::acquisition
