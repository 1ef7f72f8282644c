// Where the files of one Motion-BIDS session live: `sub-ID/ses-ID/motion/` under the dataset,
// the simulator's ground truth under derivatives/, and the way back from a motion.tsv path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace chaserig::acquisition {

inline constexpr const char* kTaskLabel = "chase";

struct SessionPaths {
  std::filesystem::path dataset;
  std::string subject;   // BIDS label without "sub-"
  std::string session;   // without "ses-"
  std::string tracksys;  // without "tracksys-"
  // A study records each task block as a run of the session (`_run-N` in every file name);
  // unset, the files carry no run entity, as a single `chaserig run` session has them.
  std::optional<int> run;

  std::filesystem::path session_dir() const;  // DATASET/sub-ID/ses-ID
  std::filesystem::path motion_dir() const;   // .../motion
  std::string prefix() const;                 // sub-ID_ses-ID_task-chase[_run-N]
  // The tracking system's files: sub-ID_ses-ID_task-chase_tracksys-T[_run-N]SUFFIX.
  std::string tracked(const std::string& suffix) const;
  std::filesystem::path motion_tsv() const;
  std::filesystem::path channels_tsv() const;
  std::filesystem::path channels_json() const;
  std::filesystem::path motion_json() const;
  std::filesystem::path events_tsv() const;
  std::filesystem::path events_json() const;
  std::filesystem::path sim_truth_json() const;
  // A live session's raw device stream, in the field's own format (pcap, hid-recorder, video):
  // DATASET/sourcedata/sub-ID/ses-ID/motion/sub-ID_ses-ID_task-chase_tracksys-T_raw.EXT (EXT may
  // have parts: a stereo pair's halves are left.avi and right.avi)
  std::filesystem::path raw_capture(const std::string& extension) const;
};

// A BIDS label is letters and digits only; throws std::invalid_argument naming `what`.
void check_bids_label(const std::string& label, const std::string& what);
// Turns any device name into a valid label ("sim", "replay", "camera0").
std::string to_bids_label(const std::string& text);

// True for a file named like a session's motion data (..._motion.tsv).
bool is_motion_tsv(const std::filesystem::path& path);

// Recovers the paths from
// `.../sub-A/ses-B/motion/sub-A_ses-B_task-chase_tracksys-T[_run-N]_motion.tsv`; throws
// std::invalid_argument when the name does not follow that pattern.
SessionPaths paths_from_motion_tsv(const std::filesystem::path& motion_tsv);
// The session a raw capture under sourcedata/ belongs to (the way back from raw_capture()), or
// nullopt for a file elsewhere (a standalone recording).
std::optional<SessionPaths> session_of_raw_capture(const std::filesystem::path& raw);

}  // namespace chaserig::acquisition
