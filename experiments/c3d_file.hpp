// A session as a C3D file (C3D.org's specification): the index fingertip as one 3-D point in
// floating-point format, Intel byte order, at the nominal rate, with the target onsets as events.
#pragma once

#include <string>
#include <vector>

#include "acquisition/dataset/target_event.hpp"
#include "experiments/resampled_path.hpp"

namespace chaserig::experiments {

// The whole file's bytes. Layout: block 1 the header (first parameter block 2, key 0x50, 1 point,
// no analog, frames 1..N, float scale, DATA_START, rate; no header events, 4-character event
// labels flagged); then the parameter section (processor type 84, Intel) with groups
// POINT (USED, FRAMES, LABELS "FINGERTIP", DESCRIPTIONS, UNITS "mm", RATE, SCALE < 0, DATA_START,
// X_SCREEN, Y_SCREEN), ANALOG (USED 0, RATE 0), EVENT (USED, TIMES as minutes and seconds,
// LABELS "Target", CONTEXTS "General", DESCRIPTIONS with the target's position), TRIAL
// (ACTUAL_START_FIELD, ACTUAL_END_FIELD as 32-bit frame numbers in two words) and
// MANUFACTURER; the last record's next-offset is 0. Then the data: per frame X, Y, Z in mm and
// a fourth float, the residual word: 0 for a valid (resampled) point, -1 for an invalid one
// (coordinates 0). POINT:FRAMES is an unsigned 16-bit integer up to 65535 frames and a float
// beyond. Past 255 events (a parameter dimension is one byte) the EVENT arrays continue in
// TIMES2, LABELS2, CONTEXTS2, DESCRIPTIONS2 ... as POINT:LABELS2 does for points.
std::string c3d_bytes(const ResampledPath& path,
                      const std::vector<acquisition::TargetEvent>& targets);

}  // namespace chaserig::experiments
