// Linear resampling of a fingertip path onto a uniform frame grid, invalid across gaps.
#include "experiments/resampled_path.hpp"

#include <cmath>

#include "fitting/core/errors.hpp"

namespace chaserig::experiments {

ResampledPath resample_path(const acquisition::MotionRecording& rec, double rate_hz) {
  ResampledPath out;
  out.rate_hz = rate_hz;
  const auto& t = rec.latency_s;
  if (t.empty()) return out;
  const double period = 1.0 / rate_hz;
  // Latency is written to the microsecond: a sample within half of one is on the frame.
  constexpr double kOnFrame_s = 0.5e-6;
  const auto frames = static_cast<std::size_t>(std::floor((t.back() + kOnFrame_s) * rate_hz)) + 1;
  out.position_m.reserve(frames);
  out.valid.reserve(frames);
  std::size_t j = 0;  // first sample at or after the frame time
  for (std::size_t k = 0; k < frames; ++k) {
    const double tk = static_cast<double>(k) * period;
    while (j < t.size() && t[j] < tk - kOnFrame_s) ++j;
    Vec3 p{};
    bool valid = false;
    if (j < t.size() && std::abs(t[j] - tk) <= kOnFrame_s) {
      valid = rec.valid[j];
      p = rec.finger_m[j];
    } else if (j > 0 && j < t.size() && rec.valid[j - 1] && rec.valid[j] &&
               t[j] - t[j - 1] <= 2.5 * period) {
      const double w = (tk - t[j - 1]) / (t[j] - t[j - 1]);
      for (int a = 0; a < 3; ++a) {
        p[a] = rec.finger_m[j - 1][a] + w * (rec.finger_m[j][a] - rec.finger_m[j - 1][a]);
      }
      valid = true;
    }
    out.position_m.push_back(valid ? p : Vec3{});
    out.valid.push_back(valid);
  }
  return out;
}

double nominal_rate_hz(const acquisition::MotionRecording& rec, std::optional<double> rate_hz) {
  if (rate_hz) return *rate_hz;
  const auto where = rec.paths.motion_json().string() + ": SamplingFrequency";
  const auto& s = rec.sidecar;
  if (!s.is_object() || !s.contains("SamplingFrequency") || !s["SamplingFrequency"].is_number() ||
      !(s["SamplingFrequency"].get<double>() > 0.0)) {
    throw InputError(where + ": missing or not a positive number; give the rate (--rate HZ)");
  }
  return s["SamplingFrequency"].get<double>();
}

}  // namespace chaserig::experiments
