// Steady and manual rig clocks, and which one a run uses.
#include "acquisition/clock.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace chaserig::acquisition {

TimeNs ns_from_seconds(double s) { return static_cast<TimeNs>(std::llround(s * 1e9)); }

TimeNs SteadyClock::now() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void SteadyClock::sleep_until(TimeNs t) {
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t)));
}

std::unique_ptr<Clock> make_run_clock(bool follows_world) {
  if (follows_world) return std::make_unique<SteadyClock>();
  return std::make_unique<ManualClock>();
}

}  // namespace chaserig::acquisition
