// Minimum-round-trip clock mapping: each block of echoes keeps its least-queued round trip, and a
// least-squares line through the kept points gives offset and drift.
#include "acquisition/natnet/natnet_clock.hpp"

#include <algorithm>
#include <cmath>

namespace chaserig::acquisition::natnet {

TimeNs ticks_to_ns(std::uint64_t ticks, std::uint64_t frequency_hz) {
  if (frequency_hz == 0) return 0;
  const std::uint64_t whole = ticks / frequency_hz, part = ticks % frequency_hz;
  // part < frequency_hz, so part * 1e9 fits 64 bits for any clock under 18 GHz.
  return static_cast<TimeNs>(whole * 1'000'000'000u + part * 1'000'000'000u / frequency_hz);
}

void ClockMapping::add_round_trip(TimeNs sent_ns, TimeNs received_ns, TimeNs server_ns) {
  if (received_ns < sent_ns) return;  // not an answer to a request of ours
  ++round_trips_;
  const Point p{server_ns, sent_ns + (received_ns - sent_ns) / 2, received_ns - sent_ns};
  if (!best_in_block_ || p.round_trip_ns < best_in_block_->round_trip_ns) best_in_block_ = p;
  if (++in_block_ < kBlock) {
    if (points_.empty()) refit();  // until the first block completes, the best so far maps
    return;
  }
  points_.push_back(*best_in_block_);
  if (points_.size() > kMaxPoints) points_.pop_front();
  best_in_block_.reset();
  in_block_ = 0;
  refit();
}

void ClockMapping::refit() {
  std::deque<Point> use = points_;
  if (use.empty() && best_in_block_) use.push_back(*best_in_block_);
  if (use.empty()) return;
  server_ref_ = use.front().server_ns;
  double min_rt = static_cast<double>(use.front().round_trip_ns);
  for (const auto& p : use) min_rt = std::min(min_rt, static_cast<double>(p.round_trip_ns));
  min_round_trip_s_ = min_rt * 1e-9;
  // Drift needs points spread over time; before that the clocks are taken to run at one rate.
  const double span_ns = static_cast<double>(use.back().server_ns - use.front().server_ns);
  if (use.size() < 3 || span_ns < 1e9) {
    const auto best = *std::min_element(use.begin(), use.end(), [](const Point& a, const Point& b) {
      return a.round_trip_ns < b.round_trip_ns;
    });
    slope_ = 1.0;
    server_ref_ = best.server_ns;
    rig_ref_ = best.rig_mid_ns;
    residual_s_ = 0.0;
    return;
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(use.size());
  const TimeNs rig0 = use.front().rig_mid_ns;
  for (const auto& p : use) {
    const double x = static_cast<double>(p.server_ns - server_ref_);
    const double y = static_cast<double>(p.rig_mid_ns - rig0);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double den = n * sxx - sx * sx;
  slope_ = den > 0 ? (n * sxy - sx * sy) / den : 1.0;
  const double intercept = (sy - slope_ * sx) / n;
  rig_ref_ = rig0 + static_cast<TimeNs>(std::llround(intercept));
  double ss = 0;
  for (const auto& p : use) {
    const double x = static_cast<double>(p.server_ns - server_ref_);
    const double r = static_cast<double>(p.rig_mid_ns - rig_ref_) - slope_ * x;
    ss += r * r;
  }
  residual_s_ = std::sqrt(ss / n) * 1e-9;
}

TimeNs ClockMapping::to_rig(TimeNs server_ns) const {
  const double dx = static_cast<double>(server_ns - server_ref_);
  return rig_ref_ + static_cast<TimeNs>(std::llround(slope_ * dx));
}

double ClockMapping::uncertainty_s() const { return min_round_trip_s_ / 2 + residual_s_; }

nlohmann::json ClockMapping::to_json() const {
  return {{"Method", "echo round trips, minimum round trip per block of " + std::to_string(kBlock) +
                         ", linear fit for drift"},
          {"RoundTrips", round_trips_},
          {"PointsFitted", points_.size()},
          {"OffsetAtReference_s", seconds_from_ns(rig_ref_ - server_ref_)},
          {"Drift_ppm", (slope_ - 1.0) * 1e6},
          {"MinRoundTrip_s", min_round_trip_s_},
          {"Uncertainty_s", uncertainty_s()}};
}

}  // namespace chaserig::acquisition::natnet
