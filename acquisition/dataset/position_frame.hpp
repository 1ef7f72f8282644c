// Which frame a session's positions are in, as its files state it: the screen frame (simulator,
// calibrated run), a device's own capture frame (uncalibrated tracker), or not known (an import).
#pragma once

#include <optional>
#include <string>

namespace chaserig::acquisition {

enum class PositionFrame { Screen, Capture, Unknown };

// "screen", "capture", "unknown": the channels.tsv reference_frame value.
const char* to_string(PositionFrame f);
// The inverse; nullopt for anything else.
std::optional<PositionFrame> position_frame_from_string(const std::string& s);

}  // namespace chaserig::acquisition
