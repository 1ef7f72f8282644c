// Validation, spike rejection and resampling of raw trajectories, then filtering, differentiation
// and drift removal per segment. Errors name the sample index and value, for fixing a bad file.
#include "fitting/preprocess.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>

#include "fitting/butterworth.hpp"
#include "fitting/core/sample_rate.hpp"
#include "fitting/core/statistics.hpp"
#include "fitting/drift.hpp"
#include "fitting/spike_filter.hpp"

namespace chaserig::fitting {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool finite(const Vec3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Central differences inside, one-sided at the two ends, of x into d (doubles or Vec3).
template <typename T>
void derivative(std::span<const T> x, double dt_s, std::span<T> d) {
  const std::size_t n = x.size();
  if (n < 2) {
    std::fill(d.begin(), d.end(), T{});
    return;
  }
  d[0] = (x[1] - x[0]) / dt_s;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt_s;
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) / (2.0 * dt_s);
}

Segment make_segment(std::span<const TimedPosition> run, double dt_s,
                     const std::vector<Biquad>& filter) {
  Segment seg;
  seg.t0_s = run.front().t_s;
  seg.dt_s = dt_s;
  const auto n = static_cast<std::size_t>(std::floor((run.back().t_s - seg.t0_s) / dt_s)) + 1;
  seg.position_m.resize(n);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = seg.time_at(i);
    while (j + 2 < run.size() && run[j + 1].t_s <= t) ++j;
    const TimedPosition& a = run[j];
    const TimedPosition& b = run[std::min(j + 1, run.size() - 1)];
    const double span = b.t_s - a.t_s;
    const double w = span > 0.0 ? std::clamp((t - a.t_s) / span, 0.0, 1.0) : 0.0;
    seg.position_m[i] = a.p + w * (b.p - a.p);
  }
  seg.filtered_position_m.resize(n);
  seg.velocity_mps.resize(n);
  seg.speed_mps.resize(n);
  filtfilt(filter, std::span<const Vec3>(seg.position_m), std::span<Vec3>(seg.filtered_position_m));
  derivative(std::span<const Vec3>(seg.filtered_position_m), dt_s,
             std::span<Vec3>(seg.velocity_mps));
  for (std::size_t i = 0; i < n; ++i) seg.speed_mps[i] = norm(seg.velocity_mps[i]);
  return seg;
}

// The recording's valid samples with their times, after the checks that name a bad sample, and
// the warnings about what was left out.
struct Collected {
  std::vector<TimedPosition> samples;
  std::vector<std::string> warnings;
};

Collected collect_samples(const RawTrajectory& raw, const PreprocessOptions& options) {
  const std::size_t n = raw.t_s.size();
  if (n == 0) throw std::invalid_argument("preprocess: the trajectory has no samples");
  if (raw.position_m.size() != n || (!raw.valid.empty() && raw.valid.size() != n)) {
    throw std::invalid_argument("preprocess: " + std::to_string(n) + " times but " +
                                std::to_string(raw.position_m.size()) + " positions and " +
                                std::to_string(raw.valid.size()) + " validity flags");
  }
  if (!(options.max_gap_s > 0.0) || !(options.min_segment_s >= 0.0) ||
      !(options.sample_rate_hz >= 0.0) || !std::isfinite(options.sample_rate_hz)) {
    throw std::invalid_argument(
        "preprocess: max_gap_s must be > 0, min_segment_s and "
        "sample_rate_hz >= 0 and finite");
  }
  Collected out;
  std::vector<TimedPosition>& samples = out.samples;
  samples.reserve(n);
  std::size_t non_finite = 0, duplicates = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = raw.t_s[i];
    if (!std::isfinite(t)) {
      throw std::invalid_argument("preprocess: time at sample " + std::to_string(i) +
                                  " is not finite (" + fmt(t) + ")");
    }
    if (i > 0 && t < raw.t_s[i - 1]) {
      throw std::invalid_argument("preprocess: time goes backwards at sample " + std::to_string(i) +
                                  " (" + fmt(t) + " s after " + fmt(raw.t_s[i - 1]) + " s)");
    }
    if (!raw.valid.empty() && !raw.valid[i]) continue;
    if (!finite(raw.position_m[i])) {
      ++non_finite;
      continue;
    }
    if (!samples.empty() && t == samples.back().t_s) {
      ++duplicates;
      continue;
    }
    samples.push_back({t, raw.position_m[i]});
  }
  if (non_finite > 0) {
    out.warnings.push_back(std::to_string(non_finite) +
                           " samples with non-finite positions treated as missing");
  }
  if (duplicates > 0) {
    out.warnings.push_back(std::to_string(duplicates) +
                           " samples repeating the previous time dropped");
  }
  return out;
}

// Preprocessing of the collected samples: the grid, spikes, segments, filtering and drift.
Preprocessed preprocess_samples(Collected collected, const PreprocessOptions& options) {
  Preprocessed out;
  out.warnings = std::move(collected.warnings);
  std::vector<TimedPosition>& samples = collected.samples;
  if (samples.size() < 2) {
    throw std::runtime_error("preprocess: too short: " + std::to_string(samples.size()) +
                             " valid samples (need at least 2)");
  }

  // Not the median step: on a grid a little off the recording's rate (times to the microsecond
  // read as 239.98 Hz for 240) the interpolation blends neighbouring samples, hiding up to 7/8
  // of the noise from the third differences it is estimated by but none of the low-passed noise
  // the fit sees (bench_recorded_accuracy: 72 of 280 recorded sessions short of the floors, 19
  // at the mean rate).
  double rate = options.sample_rate_hz;
  if (rate == 0.0) {
    std::vector<double> times(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) times[i] = samples[i].t_s;
    rate = mean_step_rate_hz(times);
  }
  {  // before spikes are dropped, whose places would look like jitter
    const double step = 1.0 / rate;
    std::size_t jittered = 0, intervals = 0;
    double sum2 = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const double d = samples[i].t_s - samples[i - 1].t_s;
      if (d > options.max_gap_s) continue;  // a gap, not jitter
      ++intervals;
      sum2 += (d - step) * (d - step);
      if (std::abs(d - step) > options.jitter_fraction * step) ++jittered;
    }
    if (jittered > 0) {
      out.warnings.push_back(
          std::to_string(jittered) + " of " + std::to_string(intervals) +
          " sample intervals off the mean step " + fmt(step) + " s by more than " +
          fmt(100.0 * options.jitter_fraction) + " % (RMS deviation " +
          fmt(std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(intervals, 1)))) +
          " s): jitter in the sample times, resampled at the recorded times");
    }
  }
  if (const std::size_t spikes = drop_spikes(samples, options.spike_m, options.max_gap_s);
      spikes > 0) {
    out.warnings.push_back(std::to_string(spikes) + " samples jumping more than " +
                           fmt(options.spike_m) +
                           " m from their neighbours (spikes or marker swaps) rejected");
    if (samples.size() < 2) throw std::runtime_error("preprocess: every sample is a spike");
  }
  if (!std::isfinite(rate) || !(2.0 * options.cutoff_hz < rate)) {
    throw std::invalid_argument("preprocess: the low-pass cutoff " + fmt(options.cutoff_hz) +
                                " Hz must be below half the sample rate " + fmt(rate) +
                                " Hz (is the time column in seconds?)");
  }
  out.sample_rate_hz = rate;
  const std::vector<Biquad> filter =
      butterworth_lowpass(options.filter_order, options.cutoff_hz, rate);

  // A grid this large means a time base far finer than the samples (or wrong time units); refuse
  // it rather than allocate without bound.
  constexpr double kMaxGridTimedPositions = 1e8;
  const double grid = (samples.back().t_s - samples.front().t_s) * rate;
  if (!(grid < kMaxGridTimedPositions)) {
    throw std::invalid_argument("preprocess: resampling " +
                                fmt(samples.back().t_s - samples.front().t_s) + " s at " +
                                fmt(rate) + " Hz needs " + fmt(grid) +
                                " samples (limit 1e8): check the time units and sample_rate_hz");
  }
  std::size_t begin = 0, dropped = 0;
  for (std::size_t i = 1; i <= samples.size(); ++i) {
    if (i < samples.size() && samples[i].t_s - samples[i - 1].t_s <= options.max_gap_s) continue;
    // A view, not a copy: for an hour's session without gaps that is every sample again.
    const std::span<const TimedPosition> run(samples.data() + begin, i - begin);
    const double length = run.back().t_s - run.front().t_s;
    if (run.size() >= 8 && length >= options.min_segment_s) {
      out.segments.push_back(make_segment(run, 1.0 / rate, filter));
    } else {
      ++dropped;
    }
    begin = i;
  }
  if (dropped > 0) {
    out.warnings.push_back(std::to_string(dropped) + " pieces shorter than " +
                           fmt(options.min_segment_s) + " s between gaps longer than " +
                           fmt(options.max_gap_s) + " s dropped");
  }
  double drift = 0.0, drift_span_s = 0.0;
  for (Segment& seg : out.segments) {
    if (const double d = remove_drift(seg, options); d > drift) {
      drift = d;
      drift_span_s = static_cast<double>(seg.size()) * seg.dt_s;
    }
  }
  if (drift > 0.0) {
    out.warnings.push_back("slow drift of " + fmt(std::round(drift * 1e4) / 1e4) + " m over " +
                           fmt(std::round(drift_span_s)) +
                           " s while the hand was still (a tracker's origin or a sliding "
                           "marker) subtracted from the positions");
  }
  if (out.segments.empty()) {
    throw std::runtime_error("preprocess: too short: no stretch of at least " +
                             fmt(options.min_segment_s) + " s without a gap longer than " +
                             fmt(options.max_gap_s) + " s");
  }
  if (out.segments.size() > 1) {
    out.warnings.push_back("split into " + std::to_string(out.segments.size()) +
                           " segments at gaps longer than " + fmt(options.max_gap_s) + " s");
  }
  double peak = 0.0, span = 0.0;
  for (const Segment& s : out.segments) {
    for (double v : s.speed_mps) peak = std::max(peak, v);
    for (int k = 0; k < 3; ++k) {
      const auto [lo, hi] =
          std::minmax_element(s.position_m.begin(), s.position_m.end(),
                              [k](const Vec3& a, const Vec3& b) { return a[k] < b[k]; });
      span = std::max(span, (*hi)[k] - (*lo)[k]);
    }
  }
  if (peak > 20.0 || span > 20.0) {
    out.warnings.push_back("positions span " + fmt(span) + " m at up to " + fmt(peak) +
                           " m/s: are they in metres?");
  }
  return out;
}

}  // namespace

Preprocessed preprocess(const RawTrajectory& raw, const PreprocessOptions& options) {
  return preprocess_samples(collect_samples(raw, options), options);
}

Preprocessed preprocess(RawTrajectory&& raw, const PreprocessOptions& options) {
  Collected collected = collect_samples(raw, options);
  raw = RawTrajectory{};  // freed before the segments' columns are allocated, which reuse it
  return preprocess_samples(std::move(collected), options);
}

double estimate_position_noise_m(const Segment& segment) {
  const std::size_t n = segment.size();
  if (n < 8) return 0.0;
  double sum_var = 0.0;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> d3(n - 3);
    for (std::size_t i = 0; i + 3 < n; ++i) {
      const auto& p = segment.position_m;
      d3[i] = std::abs(p[i + 3][k] - 3.0 * p[i + 2][k] + 3.0 * p[i + 1][k] - p[i][k]);
    }
    // A third difference of white noise has variance 20 sigma^2; MAD / 0.6745 is its sigma.
    const double sigma = median(std::move(d3)) / 0.6745 / std::sqrt(20.0);
    sum_var += sigma * sigma;
  }
  return std::sqrt(sum_var / 3.0);
}

double velocity_noise_gain(const PreprocessOptions& options, double sample_rate_hz) {
  const auto half = static_cast<std::size_t>(8.0 * sample_rate_hz / options.cutoff_hz) + 16;
  std::vector<double> impulse(2 * half + 1, 0.0);
  impulse[half] = 1.0;
  const std::vector<double> f = filtfilt(
      butterworth_lowpass(options.filter_order, options.cutoff_hz, sample_rate_hz), impulse);
  std::vector<double> v(f.size());
  derivative(std::span<const double>(f), 1.0 / sample_rate_hz, std::span<double>(v));
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return sum;
}

}  // namespace chaserig::fitting
