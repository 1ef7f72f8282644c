// Submovement decomposition of a recording: preprocessing, one windowed fit per segment
// (segment_fit), targets anchored to the hand, standard errors, extra passes and the batch.
#include "fitting/decompose.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fitting/core/parallel_for.hpp"
#include "fitting/min_jerk.hpp"
#include "fitting/segment_fit.hpp"
#include "fitting/submovement_uncertainty.hpp"

namespace chaserig::fitting {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check(const DecomposeOptions& o) {
  const bool ok = o.min_duration_s > 0.0 && o.max_duration_s >= o.min_duration_s &&
                  o.min_onset_spacing_s >= 0.0 && o.commit_s > 0.0 &&
                  o.window_s >= o.commit_s + o.max_duration_s * 0.5 && o.threshold >= 0.0 &&
                  o.window_threshold >= 0.0 && o.extra_passes >= 0 &&
                  o.max_pulses_per_window >= 1 && o.max_iterations >= 1 &&
                  o.converged_gain_fraction >= 0.0 && o.noise_gain_factor >= 0.0 &&
                  o.cancellation_weight >= 0.0 && o.velocity_fit_rate_hz >= 0.0 &&
                  std::isfinite(o.velocity_fit_rate_hz);
  if (!ok) {
    throw std::invalid_argument(
        "decompose: options need 0 < min_duration_s <= max_duration_s, commit_s > 0, window_s >= "
        "commit_s + max_duration_s / 2, and non-negative threshold, spacing, weights and "
        "velocity_fit_rate_hz");
  }
}

// A submovement starts at the previous reach target. Summing displacements from the segment's
// start would let small errors in each accumulate over a session into centimetres of drift, so
// the target is anchored to the measured hand instead: the position at its onset plus what the
// submovements still running then have yet to travel. A partial pulse starting before the first
// sample is anchored there, less what the segment's pulses travelled between its onset and then.
Vec3 anchored_start(const Segment& seg, const std::vector<Submovement>& mine, std::size_t k) {
  const double t_s = mine[k].onset_s;
  const double t_hand = std::max(t_s, seg.t0_s);
  const double x =
      std::clamp((t_hand - seg.t0_s) / seg.dt_s, 0.0, static_cast<double>(seg.size() - 1));
  const auto i = static_cast<std::size_t>(std::floor(x));
  const std::size_t j = std::min(i + 1, seg.size() - 1);
  const double w = x - static_cast<double>(i);
  Vec3 start = (1.0 - w) * seg.filtered_position_m[i] + w * seg.filtered_position_m[j];
  const auto shape = [](const Submovement& m, double t) {
    return min_jerk_position_shape((t - m.onset_s) / m.duration_s);
  };
  for (const Submovement& m : mine) {
    if (m.onset_s >= t_hand) break;
    if (t_hand > t_s) start = start - (shape(m, t_hand) - shape(m, t_s)) * m.displacement_m;
  }
  for (std::size_t e = k; e-- > 0;) {
    const Submovement& m = mine[e];
    if (m.end_s() <= t_s) continue;
    start = start + (1.0 - shape(m, t_s)) * m.displacement_m;
  }
  return start;
}

// One decomposition pass over every segment with these options; `noise_m` holds each segment's
// position noise (estimate_position_noise_m). The segments stay with the caller.
Decomposition decompose_pass(const Preprocessed& pre, const std::vector<double>& noise_m,
                             const DecomposeOptions& options) {
  Decomposition d;
  d.method = options.method;
  d.threshold = options.threshold;
  d.refit_overlaps = options.refit_overlaps;
  d.warnings = pre.warnings;
  const double gain = velocity_noise_gain(options.preprocess, pre.sample_rate_hz);
  // Fitting m parameters to low-passed noise removes about m correlation lengths of its energy,
  // counted in samples of the velocity fits' grid.
  const std::size_t stride = velocity_fit_stride(options, pre.sample_rate_hz);
  d.velocity_fit_rate_hz = pre.sample_rate_hz / static_cast<double>(stride);
  const double correlation = d.velocity_fit_rate_hz / (2.0 * options.preprocess.cutoff_hz);
  const int params = options.method == Method::Vector ? 5 : 3;

  double peak = 0.0;
  for (const Segment& s : pre.segments) {
    for (double v : s.speed_mps) peak = std::max(peak, v);
  }
  double error = 0.0, length = 0.0, noise2 = 0.0;
  std::size_t moving = 0;
  int truncated = 0, oversized = 0, oversized_kept = 0;
  for (std::size_t i = 0; i < pre.segments.size(); ++i) {
    const Segment& s = pre.segments[i];
    const double seg_peak = *std::max_element(s.speed_mps.begin(), s.speed_mps.end());
    const double sigma = std::max(noise_m[i], options.min_position_noise_m);
    noise2 += sigma * sigma;
    length += static_cast<double>(s.size()) * s.dt_s;
    if (seg_peak < options.min_peak_speed_mps) {
      for (double v : s.speed_mps) error += v * v * s.dt_s;
      continue;
    }
    ++moving;
    const double min_gain = options.noise_gain_factor * params * sigma * sigma * gain * correlation;
    SegmentFit fit = fit_segment(s, options, stride, peak, min_gain, sigma, sigma * sigma * gain);
    error += fit.error;
    oversized += fit.oversized_dropped;
    oversized_kept += fit.oversized_kept;
    truncated += static_cast<int>(fit.truncated.size());
    std::vector<Submovement> mine;
    for (const FitPulse& p : fit.pulses) {
      Submovement m;
      m.onset_s = p.onset_s;
      m.duration_s = p.duration_s;
      m.displacement_m = p.displacement_m;
      m.amplitude_m = norm(p.displacement_m);
      m.peak_speed_mps = 1.875 * m.amplitude_m / m.duration_s;
      mine.push_back(m);
    }
    for (std::size_t k = 0; k < mine.size(); ++k) mine[k].start_m = anchored_start(s, mine, k);
    const std::vector<StandardErrors> se = standard_errors(s, mine, noise_m[i]);
    for (std::size_t k = 0; k < se.size(); ++k) mine[k].se = se[k];
    d.submovements.insert(d.submovements.end(), mine.begin(), mine.end());
  }
  if (truncated > 0) {
    d.warnings.push_back(
        std::to_string(truncated) +
        " submovements cut off by the start or end of a segment dropped: less than a quarter of "
        "each was recorded");
  }
  if (oversized > 0) {
    d.warnings.push_back(std::to_string(oversized) +
                         " pulses larger than the movement around them (cancelling pairs) dropped");
  }
  if (oversized_kept > 0) {
    d.warnings.push_back(std::to_string(oversized_kept) +
                         " windows keep a pulse larger than the movement around them: without "
                         "it their fit misses the threshold");
  }
  if (moving == 0) {
    throw std::runtime_error("decompose: no movement: the peak speed " + fmt(peak) +
                             " m/s is below min_peak_speed_mps " + fmt(options.min_peak_speed_mps));
  }
  if (moving < pre.segments.size()) {
    d.warnings.push_back(std::to_string(pre.segments.size() - moving) +
                         " segments without movement left unfitted");
  }
  d.position_noise_m = std::sqrt(noise2 / static_cast<double>(pre.segments.size()));
  d.e_normalized = error / (length * peak * peak);
  d.targets = reach_targets(d.submovements);
  return d;
}

// The passes differ only in their noise test, so they share one preprocessing.
Decomposition decompose_preprocessed(Preprocessed pre, const DecomposeOptions& options) {
  std::vector<double> noise_m;
  for (const Segment& s : pre.segments) noise_m.push_back(estimate_position_noise_m(s));
  Decomposition best = decompose_pass(pre, noise_m, options);
  DecomposeOptions looser = options;
  looser.window_threshold = std::min(options.window_threshold, options.threshold);
  for (int pass = 0; pass < options.extra_passes && best.e_normalized > options.threshold; ++pass) {
    looser.noise_gain_factor *= 0.5;
    Decomposition d = decompose_pass(pre, noise_m, looser);
    if (d.e_normalized >= best.e_normalized) break;  // adding pulses no longer helps
    best = std::move(d);
  }
  if (best.e_normalized > options.threshold) {
    best.warnings.push_back("E_normalized " + fmt(best.e_normalized) + " is above the threshold " +
                            fmt(options.threshold));
  }
  best.segments = std::move(pre.segments);
  return best;
}

}  // namespace

Decomposition decompose(const RawTrajectory& raw, const DecomposeOptions& options) {
  check(options);
  return decompose_preprocessed(preprocess(raw, options.preprocess), options);
}

Decomposition decompose(RawTrajectory&& raw, const DecomposeOptions& options) {
  check(options);
  return decompose_preprocessed(preprocess(std::move(raw), options.preprocess), options);
}

std::size_t velocity_fit_stride(const DecomposeOptions& o, double rate_hz) {
  // The paper's speed fit keeps every sample: a speed has a corner wherever the velocity
  // reverses, and so is not band-limited like the velocity.
  if (!(o.velocity_fit_rate_hz > 0.0) || o.method == Method::Paper) return 1;
  // A rate read back from its step (1 / (1 / 200)) may fall a hair below a whole multiple.
  return std::max<std::size_t>(1,
                               static_cast<std::size_t>(rate_hz / o.velocity_fit_rate_hz + 1e-6));
}

std::vector<BatchItem> decompose_batch(const std::vector<RawTrajectory>& raws,
                                       const DecomposeOptions& options, unsigned threads,
                                       const std::function<void()>& on_done) {
  std::vector<BatchItem> out(raws.size());
  parallel_for(raws.size(), threads, [&](std::size_t i) {
    try {
      out[i].result = decompose(raws[i], options);
    } catch (const std::exception& e) {
      out[i].error = e.what();
    }
    if (on_done) on_done();
  });
  return out;
}

std::vector<ReachTarget> reach_targets(const std::vector<Submovement>& submovements) {
  std::vector<ReachTarget> targets;
  targets.reserve(submovements.size());
  for (const Submovement& m : submovements) targets.push_back({m.end_s(), m.end_m()});
  return targets;
}

Vec3 submovement_velocity(const std::vector<Submovement>& submovements, double t_s) {
  Vec3 v{};
  for (const Submovement& m : submovements) {
    v = v + min_jerk_speed(t_s, m.onset_s, m.duration_s, 1.0) * m.displacement_m;
  }
  return v;
}

const char* method_name(Method m) { return m == Method::Paper ? "paper" : "vector"; }

}  // namespace chaserig::fitting
