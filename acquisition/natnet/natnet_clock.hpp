// The mapping from a NatNet server's clock to the rig clock: an offset from echo round trips,
// keeping the least-queued ones (minimum round trip, as Cristian's algorithm and Lab Streaming
// Layer do), and drift from a slow linear fit over those.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition::natnet {

class ClockMapping {
 public:
  // One round trip: sent and answered on the rig clock, and the server's clock when it answered.
  void add_round_trip(TimeNs sent_ns, TimeNs received_ns, TimeNs server_ns);
  std::size_t round_trips() const { return round_trips_; }
  bool synced() const { return !points_.empty() || best_in_block_.has_value(); }
  // The rig-clock time of a server-clock time; synced() must be true.
  TimeNs to_rig(TimeNs server_ns) const;
  // Half the smallest round trip kept plus the fit's residual: how far off to_rig may be.
  double uncertainty_s() const;
  nlohmann::json to_json() const;

 private:
  struct Point {
    TimeNs server_ns, rig_mid_ns, round_trip_ns;
  };
  void refit();

  // Each block of round trips gives its least-queued one; the fit runs over the last points.
  static constexpr std::size_t kBlock = 4;
  static constexpr std::size_t kMaxPoints = 64;
  std::size_t round_trips_ = 0, in_block_ = 0;
  std::optional<Point> best_in_block_;
  std::deque<Point> points_;
  // rig = rig_ref + slope * (server - server_ref)
  TimeNs server_ref_ = 0, rig_ref_ = 0;
  double slope_ = 1.0, residual_s_ = 0.0, min_round_trip_s_ = 0.0;
};

// Server ticks to nanoseconds, without overflow for any tick count.
TimeNs ticks_to_ns(std::uint64_t ticks, std::uint64_t frequency_hz);

}  // namespace chaserig::acquisition::natnet
