// One target shown on the screen, as the events file records it: its index, the time it appeared
// (the session's `latency` time base) and its centre in the screen frame.
#pragma once

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

struct Stimulus {
  int index = 0;         // the events file's stimulus index; Submovement::stimulus refers to it
  double onset_s = 0.0;  // when the target was shown (flip time)
  Vec3 position_m{};     // screen frame; z is the screen plane (0) or unknown, see MatchOptions
};

}  // namespace chaserig::fitting
