// Butterworth low-pass design by the bilinear transform, as second-order sections, and the
// zero-phase forward-backward filter (filtfilt) with odd-reflection padding and steady-state start.
#pragma once

#include <span>
#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

// One biquad in direct form II transposed: y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

// Low-pass of `order` (1..16) with its -3 dB point at cutoff_hz (prewarped), unit gain at DC.
// Throws std::invalid_argument unless 0 < cutoff_hz < sample_rate_hz / 2.
std::vector<Biquad> butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz);

// Filters forward then backward (zero phase, squared magnitude). The ends are padded by odd
// reflection and each pass starts in the steady state of its first value, so a constant or a ramp
// passes through unchanged and the edges carry no start-up transient.
std::vector<double> filtfilt(const std::vector<Biquad>& sections, const std::vector<double>& x);
// The same on three channels at once, into `out` (x's size; throws std::invalid_argument else).
void filtfilt(const std::vector<Biquad>& sections, std::span<const Vec3> x, std::span<Vec3> out);

}  // namespace chaserig::fitting
