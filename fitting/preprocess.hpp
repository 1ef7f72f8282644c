// Preprocessing of a raw fingertip trajectory: validation, spike rejection, resampling to a grid,
// gap bridging or splitting, zero-phase low-pass, velocity and speed, slow drift removal.
#pragma once

#include <string>
#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::fitting {

// A recording as it arrives: times on the session's time base (seconds, nondecreasing),
// positions in metres. valid[i] == false marks a missing sample; an empty `valid` means all valid.
struct RawTrajectory {
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<bool> valid;
};

struct PreprocessOptions {
  double sample_rate_hz = 0.0;  // uniform grid rate; 0 = the mean rate of the regular steps
  double max_gap_s = 0.05;      // gaps up to this are bridged linearly, longer ones split segments
  double cutoff_hz = 10.0;      // Butterworth low-pass -3 dB point (per pass)
  int filter_order = 4;
  double min_segment_s = 0.3;  // shorter pieces between gaps are dropped with a warning
  // A sample farther than this from the per-axis median of it and its 3 neighbours on each side
  // is a spike or a marker swap (a jump of centimetres and back, up to 3 samples long) and is
  // dropped, then bridged like a gap. 1 cm: a hand at 3 m/s turning a corner at 250 Hz strays
  // under 4 mm from that median, and tracker noise of 1 mm never reaches it. 0 disables.
  double spike_m = 0.01;
  // Sample intervals off the mean step by more than this fraction count as jitter (warned about,
  // with their RMS; resampling onto the uniform grid interpolates at the true times).
  double jitter_fraction = 0.1;
  // Slow drift (a tracker's origin wandering, a marker sliding on the finger): over the runs of
  // samples where the hand is still (filtered speed below drift_quiet_mps) the positions should
  // not move, so what they move over all of a drift_window_s block's runs, per second still, is
  // the drift's velocity. A block where that is not ~4.5 standard errors from zero (from the
  // runs' scatter) has none; when what is left carries a segment's positions drift_m or more
  // from their start, it is subtracted from positions and velocities and warned about with its
  // size. At 0.5 mm noise a chasing hand is still ~15 % of the time and a block's velocity is
  // known to ~0.3 mm/s, so drifts of ~1.5 mm/s (9 cm a minute) and up are found. 0 disables.
  double drift_m = 0.005;
  double drift_window_s = 20.0;
  double drift_quiet_mps = 0.02;
};

// One stretch of uniform samples without a long gap: sample i is at t0_s + i * dt_s.
struct Segment {
  double t0_s = 0.0;
  double dt_s = 0.0;
  std::vector<Vec3> position_m;           // resampled, not filtered (for fits against positions)
  std::vector<Vec3> filtered_position_m;  // low-passed
  std::vector<Vec3> velocity_mps;         // derivative of the low-passed positions
  std::vector<double> speed_mps;          // |velocity| (eq. 4)

  std::size_t size() const { return position_m.size(); }
  double time_at(std::size_t i) const { return t0_s + static_cast<double>(i) * dt_s; }
  double end_s() const { return time_at(size() == 0 ? 0 : size() - 1); }
};

struct Preprocessed {
  std::vector<Segment> segments;
  std::vector<std::string> warnings;
  double sample_rate_hz = 0.0;
};

// Throws std::invalid_argument for malformed input (mismatched sizes, non-finite or backward
// time, unusable options) and std::runtime_error when no segment of usable length remains.
// Non-finite positions are treated as missing samples and reported in `warnings`.
Preprocessed preprocess(const RawTrajectory& raw, const PreprocessOptions& options = {});
// The same, freeing raw's samples as soon as they are copied (an hour's recording is then held
// once during preprocessing, not twice).
Preprocessed preprocess(RawTrajectory&& raw, const PreprocessOptions& options = {});

// Standard deviation of white position noise per axis, estimated robustly from third differences
// (the median absolute deviation; motion at these rates hardly reaches a third difference).
double estimate_position_noise_m(const Segment& segment);

// Sum of squares of the impulse response from a position sample to the filtered velocity, so
// white position noise of sigma becomes velocity noise of sigma * sqrt(this).
double velocity_noise_gain(const PreprocessOptions& options, double sample_rate_hz);

}  // namespace chaserig::fitting
