// The spike filter of preprocessing: a sample jumping centimetres from its neighbours and back
// (a tracker's glitch, a marker swap) is found by its own run's median and dropped.
#pragma once

#include <cstddef>
#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

// One recorded sample: its time on the session's time base and its position.
struct TimedPosition {
  double t_s = 0.0;
  Vec3 p{};
};

// Drops the spikes of every run between gaps longer than max_gap_s: samples farther than spike_m
// from the per-axis median of the 7 around them (a Hampel filter with a fixed threshold). A
// sample is judged by its own run only: across a gap the hand has moved on. Returns how many
// were dropped; spike_m <= 0 drops none.
std::size_t drop_spikes(std::vector<TimedPosition>& samples, double spike_m, double max_gap_s);

}  // namespace chaserig::fitting
