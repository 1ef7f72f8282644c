// The text formats of a ChaseRig session: the channel table, event columns and their sidecar,
// and how one motion or event row is printed. The readers parse what these print.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "acquisition/dataset/target_event.hpp"

namespace chaserig::acquisition {

struct Channel {
  std::string name, component, type, tracked_point, units;
};

// latency, finger_x, finger_y, finger_z, in this order (the interface).
const std::vector<Channel>& session_channels();
std::string channels_tsv_text();

// Event columns: onset duration trial_type target_x target_y target_px_x target_px_y frame.
std::string events_header();
nlohmann::json events_sidecar();

// Latency to the microsecond, positions to 0.1 micrometre; invalid positions are n/a.
std::string motion_row(double latency_s, const std::array<double, 3>& position_m, bool valid);
std::string event_row(const TargetEvent& e);
// A printed event row (without its newline) with the duration column printed anew, byte for byte
// as event_row() prints it: the writer finishes durations without keeping every event.
std::string with_event_duration(std::string_view row, double duration_s);

}  // namespace chaserig::acquisition
