// One row of a session's _events.tsv: a target shown from `onset_s` for `duration_s`, in screen
// metres and in pixels (origin top-left), with the presenter frame that showed it when known.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace chaserig::acquisition {

struct TargetEvent {
  int index = 0;
  double onset_s = 0.0;  // latency time base: seconds since session start on the rig clock
  double duration_s = 0.0;
  double x_m = 0.0, y_m = 0.0;
  double px_x = 0.0, px_y = 0.0;
  std::optional<std::int64_t> frame;
  // A study's block this target belongs to (its protocol name), the target's number within it
  // (from 1) and whether the block was practice (recorded, not for analysis). An empty block:
  // a plain session, whose events file has no block columns.
  std::string block;
  int trial = 0;
  bool practice = false;
};

}  // namespace chaserig::acquisition
