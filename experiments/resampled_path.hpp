// A session's fingertip path resampled onto its nominal rate's frame grid, as C3D and BVH hold
// motion: one frame every 1 / rate s from the session start, each valid or not.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/vec3.hpp"

namespace chaserig::experiments {

struct ResampledPath {
  double rate_hz = 0.0;
  std::vector<Vec3> position_m;  // frame k at k / rate_hz s (latency time base), screen frame
  std::vector<bool> valid;
  std::size_t frames() const { return position_m.size(); }
};

// Frames at k / rate for every k with k / rate within the recording. A frame takes the linear
// interpolation of the two samples around it when both are valid and no more than 2.5 periods
// apart (a sample on the frame's time is taken as it is); any other frame is invalid, so a gap
// is never bridged by a made-up line.
ResampledPath resample_path(const acquisition::MotionRecording& rec, double rate_hz);

// The session's nominal rate: `rate_hz` when given, else _motion.json's SamplingFrequency.
// Throws InputError naming the file and field when it is missing or not a positive number.
double nominal_rate_hz(const acquisition::MotionRecording& rec, std::optional<double> rate_hz);

}  // namespace chaserig::experiments
