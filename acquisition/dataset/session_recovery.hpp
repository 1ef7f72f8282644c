// Closing a session whose recording was interrupted (killed, power cut): the torn last row is
// cut, the sidecars get the measured totals and a note of the interruption, event durations end
// at the last sample. The result reads, validates and fits like any session.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace chaserig::acquisition {

struct RecoveryReport {
  bool was_complete = false;  // closed normally: nothing was changed
  std::vector<std::filesystem::path> motion_files;
  std::size_t samples = 0;
  double last_latency_s = 0.0;
  std::size_t truncated_bytes = 0;
  std::size_t events = 0;
};

// `session_dir` is the sub-ID/ses-ID folder. Throws std::runtime_error naming what is missing.
RecoveryReport recover_session(const std::filesystem::path& session_dir);

}  // namespace chaserig::acquisition
