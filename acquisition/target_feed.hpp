// What a source may know of the stimulus: the targets the presenter has shown, with the rig time
// of the frame that showed them. The simulated subject watches this as a person watches a screen.
#pragma once

#include <array>
#include <vector>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition {

struct ShownTarget {
  int index = 0;
  TimeNs onset_ns = 0;
  std::array<double, 2> position_m{};  // screen frame, on the screen plane
};

class TargetFeed {
 public:
  virtual ~TargetFeed() = default;
  // Appends the targets shown at or before `t` that this feed has not yet reported, in order.
  virtual void targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) = 0;
};

}  // namespace chaserig::acquisition
