// The rig clock: one monotonic clock in int64 nanoseconds that everything reads, injected so a
// live run uses the steady clock and a replay or test uses a manual clock that jumps on demand.
#pragma once

#include <cstdint>
#include <memory>

namespace chaserig::acquisition {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
inline constexpr double seconds_from_ns(TimeNs t) { return static_cast<double>(t) * 1e-9; }
TimeNs ns_from_seconds(double s);  // rounded to the nearest nanosecond

class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimeNs now() const = 0;
  // Waits until `t` (returns at once if it has passed). A manual clock jumps there instead, which
  // is what lets a simulated or replayed session run as fast as the machine allows.
  virtual void sleep_until(TimeNs t) = 0;
  virtual bool is_manual() const = 0;
};

// std::chrono::steady_clock, for live runs and --realtime.
class SteadyClock final : public Clock {
 public:
  TimeNs now() const override;
  void sleep_until(TimeNs t) override;
  bool is_manual() const override { return false; }
};

// Time moves only when told; it never goes backwards.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(TimeNs start = 0) : now_(start) {}
  TimeNs now() const override { return now_; }
  void sleep_until(TimeNs t) override { advance_to(t); }
  bool is_manual() const override { return true; }
  void advance_to(TimeNs t) { now_ = t > now_ ? t : now_; }
  void advance_by(TimeNs dt) { advance_to(now_ + dt); }

 private:
  TimeNs now_;
};

// The clock of a run: the steady clock when the world sets the pace (live hardware, a window's
// frames, a real-time replay), else a manual clock so a simulation runs as fast as it can.
std::unique_ptr<Clock> make_run_clock(bool follows_world);

}  // namespace chaserig::acquisition
