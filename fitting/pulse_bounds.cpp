// Pulses larger than the movement around them (a cancelling pair trading amplitude): the test,
// the movement's diameter it measures, and dropping such pulses from a window's fit.

#include <algorithm>
#include <array>
#include <cmath>

#include "fitting/segment_decomposer.hpp"

namespace chaserig::fitting {
namespace {

// A reach reversed before it ends (its target jumped back) shows less than its amplitude: the
// movement around a pulse may be this much smaller than it before it counts as larger.
constexpr double kReversedReach = 1.2;
// Rounds of dropping a pulse larger than the movement around it and refitting the rest.
constexpr int kMaxOversizedDrops = 4;

}  // namespace

// A lower bound of the diameter of the segment's low-passed positions, within a few per cent of
// it: their widest extent along 13 directions (axes, face and body diagonals), then the farthest
// sample from an end of that widest extent. O(n) where the exact diameter is O(n^2).
double movement_diameter(const std::vector<Vec3>& x) {
  if (x.empty()) return 0.0;
  constexpr double r2 = 0.70710678118654752, r3 = 0.57735026918962576;
  const std::array<Vec3, 13> dirs{{{1, 0, 0},
                                   {0, 1, 0},
                                   {0, 0, 1},
                                   {r2, r2, 0},
                                   {r2, -r2, 0},
                                   {r2, 0, r2},
                                   {r2, 0, -r2},
                                   {0, r2, r2},
                                   {0, r2, -r2},
                                   {r3, r3, r3},
                                   {r3, r3, -r3},
                                   {r3, -r3, r3},
                                   {-r3, r3, r3}}};
  double widest = 0.0;
  std::size_t end = 0;
  for (const Vec3& u : dirs) {
    std::size_t lo = 0;
    double least = dot(x[0], u), most = least;
    for (std::size_t i = 1; i < x.size(); ++i) {
      const double along = dot(x[i], u);
      if (along < least) least = along, lo = i;
      most = std::max(most, along);
    }
    if (most - least > widest) widest = most - least, end = lo;
  }
  for (const Vec3& q : x) widest = std::max(widest, norm(q - x[end]));
  return widest;
}

std::size_t SegmentDecomposer::sample_index(double t_s) const {
  const double x =
      std::clamp((t_s - seg_.t0_s) / seg_.dt_s, 0.0, static_cast<double>(seg_.size() - 1));
  return static_cast<std::size_t>(x);
}

// Whether a pulse is larger than everything the hand did in the segment (plus three sigmas), or
// with `reversed` than kReversedReach times it. A reach on its own never is; one whose target
// jumps back before it ends hides part of its amplitude from the whole segment as from the
// movement around it (sluggish seed 22: a 0.815 m reach reversed after 0.5 s in a minute whose
// hand spans 0.78 m), which fit_window allows where only such a pair explains a window.
bool SegmentDecomposer::larger_than_segment(const Pulse& p, bool reversed) const {
  const double diameter = reversed ? kReversedReach * movement_diameter_ : movement_diameter_;
  return amplitude(p) - 3.0 * sigma_ > diameter;
}

// Whether a pulse is larger than the whole movement around it: kReversedReach times the
// diameter of the low-passed positions over [onset - max_duration, end + max_duration] (every
// pulse overlapping this one runs inside it) plus three noise sigmas. Such a pulse is cancelled
// by others, a pair trading amplitude that the data cannot tell from a smaller fit. (Its extent
// along its own direction would be too strict, and the diameter alone too: a reach reversed
// before it ends never shows its whole amplitude; the steep subject's seed 12 holds a 0.81 m
// reach in 0.77 m of movement.)
bool SegmentDecomposer::larger_than_movement(const Pulse& p) const {
  if (larger_than_segment(p)) return true;
  const double bound = amplitude(p) / kReversedReach - 3.0 * sigma_;
  if (bound <= 0.0) return false;
  const std::size_t on = sample_index(p.onset_s), off = sample_index(p.onset_s + p.duration_s);
  const auto& x = seg_.filtered_position_m;
  if (norm(x[off] - x[on]) >= bound) return false;  // the usual case, cheaply
  const std::size_t from = sample_index(p.onset_s - o_.max_duration_s);
  const std::size_t to = sample_index(p.onset_s + p.duration_s + o_.max_duration_s);
  // The farthest sample from the onset's, then the farthest from that one: a lower bound of
  // the diameter that is nearly always it (two passes) ...
  const auto farthest = [&](const Vec3& q) {
    std::size_t best = from;
    double best_d = -1.0;
    for (std::size_t i = from; i <= to; ++i) {
      const Vec3 d = x[i] - q;
      const double d2 = dot(d, d);
      if (d2 > best_d) best_d = d2, best = i;
    }
    return best;
  };
  const std::size_t far = farthest(x[on]);
  if (norm(x[farthest(x[far])] - x[far]) >= bound) return false;
  // ... and the pairs of every fourth sample (a few ms apart) give it where that is not enough.
  const double bound2 = bound * bound;
  for (std::size_t i = from; i <= to; i += 4) {
    for (std::size_t j = i + 4; j <= to; j += 4) {
      const Vec3 d = x[j] - x[i];
      if (dot(d, d) >= bound2) return false;
    }
  }
  return true;
}

// The largest pulse larger than the movement around it, or pulses.size() if none is. Only the
// pulses this window commits are judged, and of them not one whose middle lies outside the
// window: only one flank of it is seen, so its size is unknown (it is cut off by the
// recording); a pulse the next window refits is judged there.
std::size_t SegmentDecomposer::oversized(const std::vector<Pulse>& pulses) const {
  std::size_t worst = pulses.size();
  double worst_amplitude = 0.0;
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    const double middle = pulses[k].onset_s + 0.5 * pulses[k].duration_s;
    if (middle < window_from_s_ || middle > window_to_s_ || pulses[k].onset_s >= commit_before_s_) {
      continue;
    }
    const double size = amplitude(pulses[k]);
    if (size > worst_amplitude && larger_than_movement(pulses[k])) {
      worst_amplitude = size;
      worst = k;
    }
  }
  return worst;
}

// Drops pulses larger than the movement around them, largest first, refitting the rest.
double SegmentDecomposer::drop_oversized(PulseFit& fit, std::vector<Pulse>& pulses, double sse,
                                         double free_from_s, double free_to_s, bool count) {
  if (!vector_) return sse;
  for (int round = 0; round < kMaxOversizedDrops; ++round) {
    const std::size_t k = oversized(pulses);
    if (k == pulses.size()) break;
    pulses.erase(pulses.begin() + static_cast<std::ptrdiff_t>(k));
    sse = refine(fit, pulses, free_from_s, free_to_s);
    if (count) ++oversized_dropped_;
  }
  return sse;
}

}  // namespace chaserig::fitting
