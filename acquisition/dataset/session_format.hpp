// The text formats of a ChaseRig session: the channel table, event columns and their sidecar,
// and how one motion or event row is printed. The readers parse what these print.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/target_event.hpp"
#include "acquisition/sample.hpp"

namespace chaserig::acquisition {

struct Channel {
  std::string name, component, type, tracked_point, units;
  std::string reference_frame = "n/a";  // "screen", "capture" or "unknown" for POS and ORNT
};

// latency, finger_x, finger_y, finger_z first, in this order (the interface), then what
// the device declared, in the order motion_row() prints them: device_time, arrival_time,
// finger_quat_w/x/y/z, finger_pressure, finger_tip, finger_in_range, finger_touch,
// finger_quality, capture_x/y/z (the uncalibrated position, when a calibration mapped it).
std::vector<Channel> session_channels(const SampleChannels& extra = {},
                                      PositionFrame frame = PositionFrame::Screen);
std::string channels_tsv_text(const std::vector<Channel>& channels = session_channels());
// channels.json: what each reference_frame level means, and the declared extra channels.
nlohmann::json channels_sidecar(const SampleChannels& extra = {});

// Event columns: onset duration trial_type target_x target_y target_px_x target_px_y frame.
// A study's runs add: block trial practice (TargetEvent's block, trial and practice).
std::string events_header(bool with_block = false);
nlohmann::json events_sidecar(bool with_block = false);

// Latency to the microsecond, positions to 0.1 micrometre; invalid positions are n/a.
std::string motion_row(double latency_s, const std::array<double, 3>& position_m, bool valid);
// The same row with the declared extra channels; times relative to `t0` (the session start).
std::string motion_row(double latency_s, const Sample& s, const SampleChannels& extra, TimeNs t0);
std::string event_row(const TargetEvent& e);
// A printed event row (without its newline) with the duration column printed anew, byte for byte
// as event_row() prints it: the writer finishes durations without keeping every event.
std::string with_event_duration(std::string_view row, double duration_s);

}  // namespace chaserig::acquisition
