// The dataset bookkeeping of a study: participants.tsv with its participants.json, session
// labels (the next free one, the latest), each session's scans.tsv and its protocol copy.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace chaserig::experiments {

// What participants.tsv holds of a subject; unset: n/a (or what an earlier session recorded).
struct Participant {
  std::optional<double> age;              // years
  std::optional<std::string> sex;         // male, female, other
  std::optional<std::string> handedness;  // left, right, ambidextrous
};

// "M", "f", "Female"... to BIDS' level names; throws std::invalid_argument naming `flag`.
std::string sex_level(const std::string& text, const std::string& flag);
std::string handedness_level(const std::string& text, const std::string& flag);

// Whether the subject already has a row with every field known.
bool participant_known(const std::filesystem::path& dataset, const std::string& subject);
// Adds or completes the subject's row (age, sex, handedness columns; a value already recorded is
// kept unless `p` gives another) and writes participants.json describing the columns.
void record_participant(const std::filesystem::path& dataset, const std::string& subject,
                        const Participant& p);

// The first ses-NN (01, 02, ...) the subject does not have.
std::string next_free_session(const std::filesystem::path& dataset, const std::string& subject);
// The subject's session labels, in order (numbers by value, then others by name).
std::vector<std::string> subject_sessions(const std::filesystem::path& dataset,
                                          const std::string& subject);

// sub-ID/ses-ID/sub-ID_ses-ID_scans.tsv: one row per run, `filename` relative to the session
// folder and `acq_time` (UTC, ISO 8601, the run's start `started_unix_s`), appended atomically.
void add_scan(const std::filesystem::path& session_dir, const std::string& prefix,
              const std::filesystem::path& motion_tsv, double started_unix_s);

// Whether a run that stopped for `stop_reason` (its ChaseRig.StopReason) finished its block:
// not interrupted, paused, stopped or ended by the operator, so resume does not run it again.
bool run_finished(const std::string& stop_reason);

// Where a session keeps its protocol: DATASET/code/chaserig/sub-ID_ses-ID_protocol.toml (the
// file as given) and ..._protocol-resolved.toml (seeds resolved, paths absolute).
std::filesystem::path protocol_copy(const std::filesystem::path& dataset,
                                    const std::string& subject, const std::string& session);
std::filesystem::path resolved_protocol_copy(const std::filesystem::path& dataset,
                                             const std::string& subject,
                                             const std::string& session);

}  // namespace chaserig::experiments
