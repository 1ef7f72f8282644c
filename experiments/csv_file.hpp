// A session as CSV for spreadsheets and scripts: its samples as recorded, one row each, with a
// header whose names carry the units.
#pragma once

#include <string>

#include "acquisition/dataset/session_reader.hpp"

namespace chaserig::experiments {

// "time_s,finger_x_m,finger_y_m,finger_z_m,valid": latency (s since the session start, rig
// clock) and the fingertip in the screen frame (m); an invalid sample has empty coordinates and
// valid 0.
std::string csv_text(const acquisition::MotionRecording& rec);

}  // namespace chaserig::experiments
