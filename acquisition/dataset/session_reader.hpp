// Reads a recorded session back: channels.tsv tells which motion.tsv column is which (never by
// position), n/a rows become invalid samples, and every error names the file and line.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/session_format.hpp"
#include "acquisition/dataset/target_event.hpp"
#include "fitting/core/vec3.hpp"

namespace chaserig::acquisition {

struct MotionRecording {
  SessionPaths paths;
  std::vector<Channel> channels;
  nlohmann::json sidecar;  // _motion.json, or null when missing
  std::vector<double> latency_s;
  std::vector<Vec3> finger_m;  // a fitting::RawTrajectory's type: moved there, not copied
  std::vector<bool> valid;
  // The frame channels.tsv states for finger_x/y/z; nullopt when it does not say (a session
  // written by another tool with only the required columns).
  std::optional<PositionFrame> position_frame;
  // The declared extra channels present (session_channels' names), NaN where n/a: what a replay
  // hands on, so that recording it reprints them.
  SampleChannels extra_channels;
  std::map<std::string, std::vector<double>> extra;
  std::vector<std::string> warnings;  // e.g. a truncated last row from an interrupted run
};

// Throws InputError "FILE:LINE: ..." on a malformed file. Latency must not decrease.
MotionRecording read_motion(const std::filesystem::path& motion_tsv);
std::vector<Channel> read_channels(const std::filesystem::path& channels_tsv);
std::vector<TargetEvent> read_events(const std::filesystem::path& events_tsv);

}  // namespace chaserig::acquisition
