// The windowed greedy fit of one segment, private to fitting/: its state and steps, defined in
// segment_fit.cpp (windows and growth), pulse_bounds.cpp and overlap_moves.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "fitting/pulse_fit.hpp"
#include "fitting/segment_fit.hpp"

namespace chaserig::fitting {

// The product of two pulses' displacements (Pulse::coef is per channel, not a Vec3).
inline double coef_dot(const Pulse& a, const Pulse& b) {
  return a.coef[0] * b.coef[0] + a.coef[1] * b.coef[1] + a.coef[2] * b.coef[2];
}

// A pulse's displacement, |coef| (metres, or a speed-pulse area on one channel).
inline double amplitude(const Pulse& p) { return std::hypot(p.coef[0], p.coef[1], p.coef[2]); }

// How long two pulses run together (negative: the gap between them).
inline double overlap_s(const Pulse& a, const Pulse& b) {
  return std::min(a.onset_s + a.duration_s, b.onset_s + b.duration_s) -
         std::max(a.onset_s, b.onset_s);
}

// Whether a pulse runs into its successor `b` (onset order) by more than half the shorter: the
// overlap at which the moves try a pair and a run of pairs is refitted without the cancellation
// term.
inline bool overlaps_next(const Pulse& a, const Pulse& b) {
  return a.onset_s + a.duration_s - b.onset_s > 0.5 * std::min(a.duration_s, b.duration_s);
}

// A lower bound of the diameter of low-passed positions (pulse_bounds.cpp).
double movement_diameter(const std::vector<Vec3>& x);

class SegmentDecomposer {
 public:
  SegmentDecomposer(const Segment& seg, const DecomposeOptions& o, std::size_t velocity_stride,
                    double peak_speed, double min_gain, double sigma, double noise_var)
      : seg_(seg),
        o_(o),
        vector_(o.method == Method::Vector),
        channels_(vector_ ? 3 : 1),
        peak2_(peak_speed * peak_speed),
        min_gain_(min_gain),
        sigma_(sigma),
        noise_var_(noise_var),
        cancellation_weight_(o.cancellation_weight),
        movement_diameter_(movement_diameter(seg.filtered_position_m)),
        stride_(std::max<std::size_t>(1, velocity_stride)) {}

  SegmentFit run();

 private:
  // Committed pulses that may still move at or after t (onset order; durations are bounded).
  template <typename F>
  void for_recent(double t_s, F&& f) const {
    for (std::size_t k = out_.pulses.size(); k-- > 0;) {
      if (out_.pulses[k].onset_s + o_.max_duration_s < t_s) break;
      f(out_.pulses[k]);
    }
  }

  double objective(const PulseFit& fit, double sse) const {
    return vector_ ? sse + cancellation_weight_ * fit.cancellation() : sse;
  }

  // A decision of the search: `by_objective` is taken, and noted when the same test by the
  // squared error alone (`by_error`) goes otherwise. Where none does, the search without the
  // cancellation term would retrace this one step for step (the refine and the solves see the
  // same timings), so fit_window need not run it.
  bool decide(bool by_objective, bool by_error) {
    if (by_objective != by_error) term_decided_ = true;
    return by_objective;
  }

  // A fit's penalised cost: the objective plus min_gain per pulse (the greedy's acceptance test),
  // and the same without the cancellation term, which the search without it would compare.
  struct Cost {
    double with_term = 0.0;
    double without_term = 0.0;
  };
  Cost cost_of(const PulseFit& fit, double sse, std::size_t pulses) const {
    const double count_cost = min_gain_ * static_cast<double>(pulses);
    return {objective(fit, sse) + count_cost, sse + count_cost};
  }
  bool lower(const Cost& a, const Cost& b) {
    return decide(a.with_term < b.with_term, a.without_term < b.without_term);
  }

  // The windows: their data, the greedy growth and the refit (segment_fit.cpp).
  PulseFitConfig config(PulseBasis basis, int channels, bool constant) const;
  std::vector<double> velocity_data(std::size_t i0, std::size_t i1) const;
  std::vector<double> position_data(std::size_t i0, std::size_t i1) const;
  PulseFit& position_fit();  // of the window's positions, made on first use
  double position_error(std::vector<Pulse> pulses, double from_s, double to_s);
  bool seed(const PulseFit& fit, const std::vector<bool>& excluded, Pulse& p) const;
  double refine(PulseFit& fit, std::vector<Pulse>& pulses, double free_from_s = -1e300,
                double free_to_s = 1e300);
  Cost penalised_cost(const PulseFit& fit, const std::vector<Pulse>& cand, double sse);
  int grow(PulseFit& fit, std::vector<Pulse>& pulses, double& sse, std::size_t n, double onset_min,
           double onset_max, bool bounded);
  double finish(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double fit_velocity(PulseFit& fit, std::vector<Pulse>& pulses, std::size_t n, double onset_min,
                      double onset_max);
  void fit_window(std::size_t i0, std::size_t i1, bool first, bool last, std::vector<Pulse>& carry);
  double drop_negative(PulseFit& fit, std::vector<Pulse>& pulses, double sse, double free_from_s,
                       double free_to_s);
  double total_error(std::vector<FitPulse> pulses, const std::vector<FitPulse>& extra) const;

  // Pulses larger than the movement around them (pulse_bounds.cpp).
  std::size_t sample_index(double t_s) const;
  bool larger_than_segment(const Pulse& p, bool reversed = false) const;
  bool larger_than_movement(const Pulse& p) const;
  std::size_t oversized(const std::vector<Pulse>& pulses) const;
  double drop_oversized(PulseFit& fit, std::vector<Pulse>& pulses, double sse,
                        double free_from_s = -1e300, double free_to_s = 1e300, bool count = true);

  // Moves re-trying overlapping and nested pulses (overlap_moves.cpp).
  double merge_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double nest_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double unpin(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double stretch_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double split_long(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double merge_reversal_pieces(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  double shrink_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse);
  static bool has_overlapping_run(const std::vector<Pulse>& pulses);
  double simplify(PulseFit& fit, std::vector<Pulse>& pulses, double sse);

  const Segment& seg_;
  const DecomposeOptions& o_;
  bool vector_;
  int channels_;
  double peak2_;
  double min_gain_;
  double sigma_;
  double noise_var_;            // of the velocity per sample and channel
  double cancellation_weight_;  // o_.cancellation_weight, or 0 for a fit without the term
  bool term_decided_ = false;   // a decision of the window's search went otherwise for the term
  double movement_diameter_;    // of the whole segment's low-passed positions (a lower bound)
  std::size_t stride_;          // the velocity fits' grid step, in samples
  int oversized_dropped_ = 0;
  int oversized_kept_ = 0;  // windows whose fit needs a pulse larger than the movement
  double window_from_s_ = 0.0, window_to_s_ = 0.0;  // the window being fitted
  double commit_before_s_ = 0.0;                    // and the onsets it commits
  std::size_t window_i0_ = 0, window_i1_ = 0;       // its samples
  std::optional<PulseFit> position_fit_;
  // The refines of the window's velocity fit: the span freed, the timings before and after.
  struct Refined {
    double free_from_s = 0.0, free_to_s = 0.0;
    std::vector<Pulse> start, result;
  };
  std::vector<Refined> refined_;
  // The best candidate of the window's moves by their cost without the cancellation term.
  std::vector<Pulse> unpenalised_best_;
  double unpenalised_best_cost_ = std::numeric_limits<double>::infinity();
  SegmentFit out_;
};

}  // namespace chaserig::fitting
