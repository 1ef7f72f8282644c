// A submovement recovered from a recording: one minimum-jerk displacement in the screen frame,
// on the session's `latency` time base. The decomposition produces these; matching consumes them.
#pragma once

#include <optional>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

// Standard errors of a fitted submovement (seconds, metres), from the Fisher information of the
// position fit under white Gaussian noise (submovement_uncertainty.hpp).
struct StandardErrors {
  double onset_s = 0.0;
  double duration_s = 0.0;
  double amplitude_m = 0.0;
};

struct Submovement {
  double onset_s = 0.0;
  double duration_s = 0.0;
  double amplitude_m = 0.0;     // |displacement|, the area of its speed pulse
  double peak_speed_mps = 0.0;  // 1.875 * amplitude / duration
  Vec3 start_m{};               // the previous reach target (sum of earlier displacements)
  Vec3 displacement_m{};
  std::optional<int> stimulus;       // index of the stimulus it serves, once matched
  std::optional<StandardErrors> se;  // from the decomposition; absent when not known

  double end_s() const { return onset_s + duration_s; }
  Vec3 end_m() const { return start_m + displacement_m; }
};

}  // namespace chaserig::fitting
