// The presenter interface: it shows the schedule on the rig clock and stamps each target change
// at the frame that showed it. It is also the TargetFeed a simulated subject watches.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "acquisition/target_feed.hpp"
#include "stimulus/display_geometry.hpp"
#include "stimulus/schedule.hpp"

namespace chaserig::stimulus {

using acquisition::TimeNs;

struct Onset {
  int index = 0;
  TimeNs time_ns = 0;                 // rig clock of the flip (headless: the scheduled time)
  std::optional<std::int64_t> frame;  // presenter frame counter, where there are frames
  double x_m = 0.0, y_m = 0.0;
  double px_x = 0.0, px_y = 0.0;
};

class Presenter : public acquisition::TargetFeed {
 public:
  virtual void start(TimeNs session_start_ns) = 0;
  // Shows what is due at `now` (a window also draws and flips). Cheap when nothing changes.
  virtual void update(TimeNs now) = 0;
  // Onsets stamped since the last call, in order.
  virtual std::vector<Onset> take_onsets() = 0;
  // The operator asked to end the session (Esc in a window).
  virtual bool quit_requested() const { return false; }
  virtual void stop() {}
};

}  // namespace chaserig::stimulus
