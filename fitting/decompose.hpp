// Submovement decomposition of a recorded trajectory (paper section 3.2 and the vector method):
// from raw positions to minimum-jerk submovements, their reach targets and the fit error.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fitting/preprocess.hpp"
#include "fitting/submovement.hpp"

namespace chaserig::fitting {

enum class Method {
  Paper,   // tangential speed as a sum of speed bells (eq. 5), then displacements (eq. 8-9)
  Vector,  // the velocity vector as superposed minimum-jerk displacements (the default)
};

struct DecomposeOptions {
  Method method = Method::Vector;
  PreprocessOptions preprocess;
  // The fit stops when the session's E_normalized is at or below `threshold`, or when adding
  // pulses no longer helps: a pass whose windows each add pulses while they beat the noise test
  // below; if E_normalized is still above the threshold, up to `extra_passes` more passes with a
  // noise test half as strict each, keeping the best. 0.01 (an RMS velocity error of 10% of the
  // peak speed) accepts real drawing movements (li-square: 1.1e-4..3.3e-3) and is far above the
  // noise floor of simulated sessions (~1.3e-5 at 240 Hz, 0.5 mm).
  double threshold = 0.01;
  int extra_passes = 2;
  // Inside a pass a window stops adding pulses once its own E_normalized is at or below this.
  // It sits below the noise floor of a good tracker (~2e-5 at 240 Hz and 0.5 mm), so the noise
  // test ends a window's fit: a value high enough to end it first (1e-4 and up) leaves 1-2 cm
  // corrections unfitted (benchmark: vector F1 drops from 0.99-1.00 to 0.91-0.95 at 1e-4),
  // because a 1 cm pulse adds only ~3e-5 to a 4 s window's E_normalized.
  double window_threshold = 1e-5;
  double min_duration_s = 0.1;
  double max_duration_s = 1.5;
  // Closer onsets let pairs of pulses trade amplitude and fall into local minima (benchmark: at
  // 0.02 s slow-reach sessions lose 0.1-0.3 of duration R^2); 80 ms still separates a reach
  // from a target jump 0.1 s later and from most corrections.
  double min_onset_spacing_s = 0.08;
  // Long segments are fitted in windows of window_s; pulses starting in the first commit_s of a
  // window are kept, the rest seed the next window, so cost grows linearly with length.
  double window_s = 4.0;
  double commit_s = 3.0;
  int max_pulses_per_window = 30;
  int max_iterations = 40;  // Levenberg-Marquardt iterations per refinement
  // A velocity refinement stops when a step gains less than this fraction of min_gain (what a
  // pulse must gain to be kept; see noise_gain_factor): 0 runs each to a relative gain of 1e-7.
  double converged_gain_fraction = 0.0;
  // After adding a pulse only pulses within this of it are refined; all are refined together
  // once per window.
  double local_refine_s = 0.5;
  // Vector method: the velocity fits run on every m-th sample, m = floor(rate /
  // velocity_fit_rate_hz) (at least 1; 0: every sample). The velocities are low-passed at
  // cutoff_hz (10 Hz; a 4th-order filter run both ways is down 96 dB at 40 Hz), so an 80 Hz grid
  // still holds all they say: 240 and 250 Hz trackers are fitted on every third sample, 360 Hz on
  // every fourth, 120 Hz and below on all. Benchmark (bench_decompose_accuracy, seeds 1-100, 14
  // conditions): 69 of 1,400 sessions short of the floors against 72 on every sample, 100 Hz 74,
  // 60 Hz 72, for 0.63-0.75x its in-process CPU at 240 Hz. The positions' fits, whose noise is
  // white, and the paper's speed fit keep every sample.
  double velocity_fit_rate_hz = 80.0;
  // A new pulse must lower the squared error by this many times what fitting its parameters to
  // pure noise would (noise estimated from the positions), else adding pulses "no longer helps".
  double noise_gain_factor = 4.0;
  // The noise is taken to be at least this: real movements are not exactly minimum-jerk, and a
  // tracker precise to microns would otherwise have every wiggle of the hand fitted.
  double min_position_noise_m = 3e-4;
  // Vector method: weight of the speed term, sum_t (sum_k |v_k| - |sum_k v_k|)^2, which counts
  // the path speed of pulses that cancel each other, against the squared velocity error. It enters
  // the greedy acceptance test (a new pulse must lower error + weight * term), not the
  // least-squares refinement, so displacements stay a linear solve. Benchmark: 0.05 lifts
  // amplitude R^2 of fast reaches from 0.59 to 1.00 at 0.02 s spacing; at 0 F1 stays >= 0.98.
  double cancellation_weight = 0.05;
  // Vector method: where pulses overlap strongly (by more than half the shorter), a window is
  // also fitted without the cancellation term, a long pulse is tried half as long again, one
  // running under a shorter successor two thirds as long, of two pulses pressed together at
  // min_onset_spacing one is tried away, two in similar directions are tried merged into one,
  // and (without the term) a reversal's pieces are tried as its two reaches; each stands only
  // when it lowers the noise-penalised error (README: The ceiling). This recovers overlapping
  // reaches after target jumps (bench_decompose_accuracy 20 60 1, 240 Hz / 0.5 mm, worst of seeds
  // 1-20: duration R^2 0.79 -> 0.91 for the paper set, 0.74 -> 0.96 for quick subjects, 0.76 ->
  // 0.96 for sluggish ones) for 1.4-2.3x the CPU.
  bool refit_overlaps = true;
  bool refine_positions = true;  // vector method: last refinement against the unfiltered positions
  double min_peak_speed_mps = 0.02;  // a segment slower than this everywhere has no movement
};

struct ReachTarget {
  double time_s = 0.0;  // the end of the submovement that aims at it
  Vec3 position_m{};
};

struct Decomposition {
  Method method = Method::Vector;
  double threshold = 0.0;
  bool refit_overlaps = true;         // the options' refit_overlaps, for the record
  double velocity_fit_rate_hz = 0.0;  // the rate of the grid the velocity fits ran on
  // Eq. 7 made dimensionless: E / ((tf - t0) * max|v|^2), with E = integral of |v - v_model|^2 dt
  // (eq. 6) over all segments, tf - t0 their total length and max|v| the peak observed speed.
  // v is the tangential speed for Method::Paper and the velocity vector for Method::Vector (then
  // |v - v_model| is a vector norm, a stricter error than the speed's).
  double e_normalized = 0.0;
  std::vector<Submovement> submovements;  // by onset; start = previous target
  std::vector<ReachTarget> targets;       // one per submovement, at its end
  std::vector<std::string> warnings;
  std::vector<Segment> segments;  // the preprocessed input
  double position_noise_m = 0.0;  // estimated white noise per axis
};

// The step, in samples of a `rate_hz` recording, of the grid the velocity fits run on
// (DecomposeOptions::velocity_fit_rate_hz).
std::size_t velocity_fit_stride(const DecomposeOptions& o, double rate_hz);

// Throws what preprocess() throws, and std::runtime_error when no segment shows movement.
Decomposition decompose(const RawTrajectory& raw, const DecomposeOptions& options = {});
// The same, freeing raw's samples once preprocessing has copied them.
Decomposition decompose(RawTrajectory&& raw, const DecomposeOptions& options = {});

struct BatchItem {
  Decomposition result;
  std::string error;  // empty on success, else the exception's message
};
// Decomposes each trajectory on its own thread, using up to `threads` cores (0 = all).
// `on_done`, when given, is called after each trajectory (from the worker that did it, so it
// must be thread-safe): for progress reports.
std::vector<BatchItem> decompose_batch(const std::vector<RawTrajectory>& raws,
                                       const DecomposeOptions& options = {}, unsigned threads = 0,
                                       const std::function<void()>& on_done = {});

// The reach target sequence: each submovement's end time and end point.
std::vector<ReachTarget> reach_targets(const std::vector<Submovement>& submovements);
// Velocity of the superposed submovements at t.
Vec3 submovement_velocity(const std::vector<Submovement>& submovements, double t_s);

const char* method_name(Method m);

}  // namespace chaserig::fitting
