// The moves that re-try a window's overlapping and nested pulses (simplify, unpin, stretch,
// shrink, merge, nest, and the regrow of long patched pulses), each kept only when it lowers the
// noise-penalised cost.

#include <algorithm>
#include <cmath>
#include <optional>

#include "fitting/segment_decomposer.hpp"

namespace chaserig::fitting {
namespace {

// A pulse overlapping one this many times its amplitude may be a patch over a local minimum.
constexpr double kNestedRatio = 2.0;
// Onsets this close to min_onset_spacing apart are pressed against the bound (see unpin).
constexpr double kPinned_s = 1e-3;
// A pulse overlapping its successor is tried this many times as long (see stretch_overlapping).
constexpr double kStretch = 1.5;
// Runs of this many strongly overlapping pulses make a window be fitted again without the
// cancellation term (see fit_window). Runs of 3 catch fewer (benchmark, seeds 1-10 at 240 Hz /
// 0.5 mm: worst duration R^2 of the paper set 0.93 against 0.97 with pairs, slow 0.83 against
// 0.92) for 10-30 % less CPU.
constexpr int kMinRun = 2;
// Seeds are at most this long (kMaxSeedDuration_s in segment_fit.cpp): a pulse longer grew so,
// and may be two reaches in one direction (see split_long; 0.5 counted as 0.6, 0.75 one more).
constexpr double kSplitMin_s = 0.6;
// A long pulse is regrown from up to this many seeds (see split_long): two or three, the better
// kept (seeds short of the floors over seeds 1-100: 83 with two, 82 with three or the better).
constexpr int kSplitSeeds = 3;

// Two pulses touching (overlapping by less than half the shorter) are tried merged when their
// directions are within this cosine: one reach split into two collinear pieces end to end
// (fast seed 10 at 120 Hz: a 2.1 cm reach of 0.31 s at 42.62 s fitted as 0.9 and 1.1 cm pieces
// of 0.17 and 0.13 s overlapping by 0.05 s).
constexpr double kCollinear = 0.9;
// A pulse's parameters: onset, duration and a displacement on each axis.
constexpr double kPulseParameters = 5.0;

// Whether `host` holds `q` nested in it: kNestedRatio times q's amplitude, covering half of q.
bool nests(const Pulse& host, const Pulse& q) {
  return amplitude(host) >= kNestedRatio * amplitude(q) && overlap_s(host, q) >= 0.5 * q.duration_s;
}

}  // namespace

// A long reach overlapped by the next one can also settle as two pulses in its direction, the
// first cut short where the second takes over (its seed stopped at the neighbour's rise). Each
// pulse overlapping its successor by more than half the shorter, in a direction within 90
// degrees of it, is tried merged with it into one pulse over both spans, the neighbourhood
// refitted; it stands when it lowers the penalised cost (the greedy's acceptance test).
double SegmentDecomposer::merge_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  Cost cost = cost_of(fit, sse, pulses.size());
  bool tried = false;
  for (std::size_t k = 0; k + 1 < pulses.size();) {
    const Pulse& a = pulses[k];
    const Pulse& b = pulses[k + 1];
    const double a_end = a.onset_s + a.duration_s, b_end = b.onset_s + b.duration_s;
    const double along = coef_dot(a, b);
    const bool collinear_touching =
        overlap_s(a, b) > 0.0 && along > kCollinear * amplitude(a) * amplitude(b);
    if (!(overlaps_next(a, b) || collinear_touching) || along <= 0.0) {
      ++k;
      continue;
    }
    std::vector<Pulse> cand = pulses;
    cand[k].duration_s =
        std::clamp(std::max(a_end, b_end) - a.onset_s, o_.min_duration_s, o_.max_duration_s);
    cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    const double from = a.onset_s - o_.local_refine_s;
    const double to = std::max(a_end, b_end) + o_.local_refine_s;
    const Cost c = penalised_cost(fit, cand, refine(fit, cand, from, to));
    tried = true;
    // Within one pulse's noise gain the velocities hardly tell one reach from two pieces of it;
    // the positions do (see position_error), where each pulse pays its parameters' noise gain.
    // A merged candidate of lower cost stands outright, having a pulse fewer as well; the
    // stretch, which keeps the count, lets the positions decide on either side of the fit.
    std::optional<bool> positions_prefer;
    const auto accept = [&](double cand_cost, double cost_now) {
      if (cand_cost < cost_now || cand_cost - cost_now >= min_gain_) return cand_cost < cost_now;
      if (!positions_prefer) {
        const double pulse_gain = o_.noise_gain_factor * kPulseParameters * sigma_ * sigma_;
        positions_prefer =
            position_error(cand, from, to) < position_error(pulses, from, to) + pulse_gain;
      }
      return *positions_prefer;
    };
    if (decide(accept(c.with_term, cost.with_term), accept(c.without_term, cost.without_term))) {
      cost = c;
      pulses = std::move(cand);
    } else {
      ++k;
    }
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// A long reach with a shorter one starting under it and ending near its end can settle the
// other way round: the short pulse first, at the long one's onset, and a long one started late,
// the two staggered (slow seed 20: a 0.84 s reach of 0.47 m at 8.78 s and a 0.43 s one of 0.11 m
// at 9.04 s fitted as 0.49 s and 0.11 m at 8.78 s, then 0.77 s and 0.25 m at 8.86 s, at the
// noise but a pulse's noise gain above the pair). Each pulse overlapping its successor by more
// than half the shorter, the successor longer and ending later, is tried nested instead: it
// spans both, and the successor, as long as it was, ends where the successor ended; the
// neighbourhood refitted, it stands when it lowers the penalised cost by one pulse's noise gain.
double SegmentDecomposer::nest_overlapping(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  Cost cost = cost_of(fit, sse, pulses.size());
  bool tried = false;
  for (std::size_t k = 0; k + 1 < pulses.size(); ++k) {
    const Pulse& a = pulses[k];
    const Pulse& b = pulses[k + 1];
    const double a_end = a.onset_s + a.duration_s, b_end = b.onset_s + b.duration_s;
    if (!overlaps_next(a, b) || b.duration_s <= a.duration_s || b_end <= a_end) {
      continue;
    }
    std::vector<Pulse> cand = pulses;
    cand[k].duration_s = std::clamp(b_end - a.onset_s, o_.min_duration_s, o_.max_duration_s);
    cand[k + 1].duration_s = a.duration_s;
    cand[k + 1].onset_s =
        std::clamp(b_end - a.duration_s, a.onset_s + o_.min_onset_spacing_s, b.onset_max_s);
    const double from = a.onset_s - o_.local_refine_s;
    const double to = b_end + o_.local_refine_s;
    const Cost c = penalised_cost(fit, cand, refine(fit, cand, from, to));
    tried = true;
    // With as many pulses, it must win by one pulse's noise gain: closer, the two are the same
    // fit to the data (a correction nested under the next reach is one stretched under it: paper
    // seed 15 at 120 Hz), and the fit the search found stands.
    const auto accept = [&](double cand_cost, double cost_now) {
      return cand_cost + min_gain_ < cost_now;
    };
    if (decide(accept(c.with_term, cost.with_term), accept(c.without_term, cost.without_term))) {
      cost = c;
      pulses = std::move(cand);
    }
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// Pulses pressed against each other at min_onset_spacing are a search stopped by the bound,
// not a fit (a run of them 80 ms apart patches two or three overlapping reaches). Of each such
// pair, removing either is tried, its neighbourhood refitted; the better stands when it lowers
// the penalised cost (the greedy's acceptance test).
double SegmentDecomposer::unpin(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  Cost cost = cost_of(fit, sse, pulses.size());
  bool tried = false;
  for (std::size_t k = 1; k < pulses.size();) {
    if (pulses[k].onset_s - pulses[k - 1].onset_s > o_.min_onset_spacing_s + kPinned_s) {
      ++k;
      continue;
    }
    const double from = pulses[k - 1].onset_s - o_.local_refine_s;
    const double to = std::max(pulses[k - 1].onset_s + pulses[k - 1].duration_s,
                               pulses[k].onset_s + pulses[k].duration_s) +
                      o_.local_refine_s;
    std::vector<Pulse> best;
    for (const std::size_t drop : {k - 1, k}) {
      std::vector<Pulse> cand = pulses;
      cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(drop));
      const Cost c = penalised_cost(fit, cand, refine(fit, cand, from, to));
      if (lower(c, cost)) cost = c, best = std::move(cand);
    }
    tried = true;
    if (best.empty()) {
      ++k;
    } else {
      pulses = std::move(best);
      k = std::max<std::size_t>(1, k - 1);
    }
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// A long reach overlapped by the next one seeds narrow (the residual's half-maximum span ends
// where the next begins) and can settle short, its tail patched by small pulses. Each pulse
// overlapping its successor by more than half the shorter is tried kStretch times as long,
// alone and without that successor, its neighbourhood refitted; the best stands when it lowers
// the penalised cost (the greedy's acceptance test).
double SegmentDecomposer::stretch_overlapping(PulseFit& fit, std::vector<Pulse>& pulses,
                                              double sse) {
  Cost cost = cost_of(fit, sse, pulses.size());
  for (std::size_t k = 0; k + 1 < pulses.size(); ++k) {
    const Pulse& a = pulses[k];
    const Pulse& b = pulses[k + 1];
    if (!overlaps_next(a, b) || a.duration_s * kStretch > o_.max_duration_s) {
      continue;
    }
    const double from = a.onset_s - o_.local_refine_s;
    const double to = a.onset_s + a.duration_s * kStretch + o_.local_refine_s;
    std::vector<Pulse> best;
    for (const bool drop_next : {false, true}) {
      std::vector<Pulse> cand = pulses;
      cand[k].duration_s *= kStretch;
      if (drop_next) cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      const Cost c = penalised_cost(fit, cand, refine(fit, cand, from, to));
      // With as many pulses, a stretched fit within one pulse's noise gain of the other is the
      // same fit to the velocities; the positions decide (see position_error).
      std::optional<bool> positions_prefer;
      const auto accept = [&](double cand_cost, double cost_now) {
        if (drop_next) return cand_cost < cost_now;
        if (std::abs(cand_cost - cost_now) >= min_gain_) return cand_cost < cost_now;
        if (!positions_prefer) {
          positions_prefer = position_error(cand, from, to) < position_error(pulses, from, to);
        }
        return *positions_prefer;
      };
      if (decide(accept(c.with_term, cost.with_term), accept(c.without_term, cost.without_term))) {
        cost = c, best = std::move(cand);
      }
    }
    if (!best.empty()) pulses = std::move(best);
  }
  return fit.solve(pulses);  // the fit last solved a candidate, perhaps a refused one
}

// A correction just before a larger reach, or before one in the opposite direction, can settle
// too long: its tail runs under the successor and trades displacement with it, an equally good
// fit (or a local minimum: sluggish seed 10 at 100 Hz, a 1.5 cm correction of 0.45 s fitted as
// 3.7 cm over 0.8 s against an opposite pulse). So can the first of two reaches in nearly one
// direction, larger than the second: stretched over both, it takes the second's share along
// their common direction and leaves it small and turned aside (paper seed 75 at 120 Hz: reaches
// of 0.45 and 0.46 s, 6 and 12 cm, 0.2 s apart at 6.88 s fitted as 0.71 s and 13 cm, then 6.5 cm
// turned by 25 degrees; fast seed 59: 0.35 s and 25 cm, 0.33 s and 33 cm, 0.14 s apart, fitted as
// 0.50 s and 46 cm, then 15 cm). Each pulse longer than its successor and covering more than half
// of it is tried 1 / kStretch as long, its neighbourhood refitted, and where they are opposed also
// without the successor (flat seed 7: reaches of 0.6 and 0.5 s at 10.41 and 10.75 s fitted as a
// 0.87 s pulse of twice the first's amplitude, cancelled by an opposite one between them). The
// better stands when it lowers the penalised cost without raising the error by more than one
// pulse's noise gain: the shorter fit explains the data as well and cancels less; one that only
// trades error for less cancellation would break up true reversals.
double SegmentDecomposer::shrink_overlapping(PulseFit& fit, std::vector<Pulse>& pulses,
                                             double sse) {
  Cost cost = cost_of(fit, sse, pulses.size());
  bool tried = false;
  for (std::size_t k = 0; k + 1 < pulses.size(); ++k) {
    const Pulse& a = pulses[k];
    const Pulse& b = pulses[k + 1];
    const double along = coef_dot(a, b);
    if (a.onset_s + a.duration_s - b.onset_s <= 0.5 * b.duration_s ||
        a.duration_s <= b.duration_s || a.duration_s / kStretch < o_.min_duration_s) {
      continue;
    }
    const double from = a.onset_s - o_.local_refine_s;
    const double to = a.onset_s + a.duration_s + o_.local_refine_s;
    std::vector<Pulse> best;
    double best_sse = sse;
    for (const bool drop_next : {false, true}) {
      if (drop_next && along >= 0.0) break;
      std::vector<Pulse> cand = pulses;
      cand[k].duration_s /= kStretch;
      if (drop_next) cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      const double cand_sse = refine(fit, cand, from, to);
      const Cost c = penalised_cost(fit, cand, cand_sse);
      tried = true;
      const bool close = cand_sse <= sse + min_gain_;
      if (decide(c.with_term < cost.with_term && close,
                 c.without_term < cost.without_term && close)) {
        cost = c;
        best_sse = cand_sse;
        best = std::move(cand);
      }
    }
    if (!best.empty()) {
      sse = best_sse;
      pulses = std::move(best);
    }
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// Two reaches in one direction a fraction of a second apart can settle as one long pulse over
// both, its misfit patched by small pulses nested in it (paper seed 79 at 250 Hz: reaches of
// 0.58 and 0.50 s at 55.79 and 56.10 s fitted as a 1.03 s pulse and four patches, where the fit
// without the cancellation term, too, settles at 1.4 times the noise). In the fit without the
// term, each pulse longer than any seed with a pulse nested in it (kNestedRatio times smaller,
// half inside it) is tried regrown: it and the pulses nested in it removed, pulses seeded in turn
// where the residual over its span is largest (the greedy's own seeds), each refitted there, and
// two and three pulses spread evenly over its span instead; the best stands when it lowers the
// penalised cost (the greedy's acceptance test), an even spread with no fewer pulses by one
// pulse's noise gain. Under the term a long pulse and its patches may be what keeps a cancelling
// pair out, and the refit without it then decides (seeds short of the floors over seeds 1-100:
// 84 with the move in both searches, 82 in the one without the term).
double SegmentDecomposer::split_long(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  if (cancellation_weight_ > 0.0) return sse;
  Cost cost = cost_of(fit, sse, pulses.size());
  const std::size_t n = fit.size();
  const double t0 = fit.time_at(0);
  const auto index = [&](double t_s) {
    return static_cast<std::size_t>(
        std::clamp(std::round((t_s - t0) / fit.dt_s()), 0.0, static_cast<double>(n)));
  };
  bool tried = false;
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    const Pulse p = pulses[k];
    if (p.duration_s <= kSplitMin_s) continue;
    const double p_end = p.onset_s + p.duration_s;
    std::vector<Pulse> rest;  // the pulses but p and those nested in it
    for (std::size_t j = 0; j < pulses.size(); ++j) {
      if (j != k && !nests(p, pulses[j])) rest.push_back(pulses[j]);
    }
    if (rest.size() + 1 == pulses.size()) continue;  // no patch
    std::vector<bool> excluded(n, true);
    for (std::size_t i = index(p.onset_s); i < index(p_end); ++i) excluded[i] = false;
    const double from = p.onset_s - o_.local_refine_s, to = p_end + o_.local_refine_s;
    std::vector<Pulse> chosen;
    const auto try_candidate = [&](const std::vector<Pulse>& cand, double cand_sse, double margin) {
      const Cost c = penalised_cost(fit, cand, cand_sse);
      if (lower({c.with_term + margin, c.without_term + margin}, cost)) cost = c, chosen = cand;
    };
    std::vector<Pulse> cand = rest;
    fit.solve(cand);
    for (int added = 0; added < kSplitSeeds; ++added) {
      Pulse s;
      s.onset_min_s = p.onset_min_s;
      s.onset_max_s = p.onset_max_s;
      if (!seed(fit, excluded, s)) break;
      cand.push_back(s);
      const double cand_sse = refine(fit, cand, from, to);
      tried = true;
      if (added > 0) try_candidate(cand, cand_sse, 0.0);
    }
    // The same numbers of pulses spread evenly over p's span, each overlapping the next by half:
    // reaches in a row each a fraction of the one before (paper seed 79 at 120 Hz: 5, 28 and
    // 24 cm reaches of 0.5-0.6 s at 55.59-56.10 s fitted as one 1.13 s pulse and three
    // patches), whose residual's largest bump, once p is removed, is their sum, so that a seed
    // there grows into one long pulse again. With no fewer pulses such a spread must win by one
    // pulse's noise gain: it also re-times pulses that are no patches (sluggish seed 43 at
    // 100 Hz: a 0.68 s reach split into three that came back as itself, moving a 1.8 cm
    // correction before it from 0.49 to 0.78 s for 5e-5 of error).
    for (int pieces = 2; pieces <= kSplitSeeds; ++pieces) {
      cand = rest;
      const double step = p.duration_s / (pieces + 1);
      for (int i = 0; i < pieces; ++i) {
        Pulse q = p;
        q.onset_s = p.onset_s + i * step;
        q.duration_s = std::max(o_.min_duration_s, 2.0 * step);
        cand.push_back(q);
      }
      const double cand_sse = refine(fit, cand, from, to);
      tried = true;
      try_candidate(cand, cand_sse, cand.size() < pulses.size() ? 0.0 : min_gain_);
    }
    if (!chosen.empty()) pulses = std::move(chosen);
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// A reversal's two reaches can each settle as pieces in its direction, the pieces cancelling less
// than the pair would (sluggish seed 17 at 240 Hz: reaches of 0.35 m out and 0.54 m back 0.21 s
// apart at 44.83 s fitted as two pulses of 4.5 and 8 cm out, then 5 and 27 cm back; slow seed 19:
// 0.64 m out and 0.59 m back 0.29 s apart at 50.40 s fitted as 0.33 m out and three pieces of 0.7,
// 9 and 18 cm back). In the fit without the cancellation term, wherever a pulse runs into an
// opposed successor by more than half the shorter, the pieces of each reach are tried merged: the
// pulses before in the first one's direction that run on past the successor's onset, and those
// after in the successor's direction that start before the first one ends, each group as one
// pulse from its first onset to the end of both groups (a reversal's first reach runs on under
// the second: merged over its own pieces' span alone it settled as 0.39 s where the reach lasts
// 0.76 s), the span refitted; it stands when it lowers the penalised cost (the greedy's acceptance
// test). Under the term the move changed no session of the benchmark, so it runs without it alone.
double SegmentDecomposer::merge_reversal_pieces(PulseFit& fit, std::vector<Pulse>& pulses,
                                                double sse) {
  if (cancellation_weight_ > 0.0) return sse;
  Cost cost = cost_of(fit, sse, pulses.size());
  bool tried = false;
  const auto end_of = [](const Pulse& p) { return p.onset_s + p.duration_s; };
  for (std::size_t k = 0; k + 1 < pulses.size(); ++k) {
    const Pulse& out = pulses[k];
    const Pulse& back = pulses[k + 1];
    if (!overlaps_next(out, back) || coef_dot(out, back) >= 0.0) continue;
    std::size_t a0 = k, b1 = k + 2;
    while (a0 > 0 && coef_dot(pulses[a0 - 1], out) > 0.0 && end_of(pulses[a0 - 1]) > back.onset_s) {
      --a0;
    }
    while (b1 < pulses.size() && coef_dot(pulses[b1], back) > 0.0 &&
           pulses[b1].onset_s < end_of(out)) {
      ++b1;
    }
    if (b1 - a0 < 3) continue;  // one pulse each way: nothing to merge
    double end = -1e300;
    for (std::size_t j = a0; j < b1; ++j) end = std::max(end, end_of(pulses[j]));
    std::vector<Pulse> cand(pulses.begin(), pulses.begin() + static_cast<std::ptrdiff_t>(a0));
    for (const std::size_t first : {a0, k + 1}) {
      Pulse merged = pulses[first];
      merged.duration_s = std::clamp(end - merged.onset_s, o_.min_duration_s, o_.max_duration_s);
      cand.push_back(merged);
    }
    cand.insert(cand.end(), pulses.begin() + static_cast<std::ptrdiff_t>(b1), pulses.end());
    const double from = pulses[a0].onset_s - o_.local_refine_s, to = end + o_.local_refine_s;
    const Cost c = penalised_cost(fit, cand, refine(fit, cand, from, to));
    tried = true;
    if (lower(c, cost)) {
      cost = c;
      pulses = std::move(cand);
      k = a0;  // the merged pair sits at a0 and a0 + 1; go on after it
    }
  }
  return tried ? fit.solve(pulses) : sse;  // the fit last solved a candidate
}

// Whether kMinRun consecutive pulses each overlap the next by more than half the shorter one:
// the patchwork a penalised fit puts where the data want a cancelling pair.
bool SegmentDecomposer::has_overlapping_run(const std::vector<Pulse>& pulses) {
  int run = 1;
  for (std::size_t k = 1; k < pulses.size(); ++k) {
    run = overlaps_next(pulses[k - 1], pulses[k]) ? run + 1 : 1;
    if (run >= kMinRun) return true;
  }
  return false;
}

// Greedy additions can settle where a small pulse nested in larger ones props up a mis-sized
// neighbour: two reaches fitted as one plus small patches, or a reach cut short and completed by
// patches. Each nested pulse, smallest first, is removed and its neighbourhood refitted when
// that does not raise the penalised cost: the objective plus min_gain per pulse, which is the
// greedy's own acceptance test.
double SegmentDecomposer::simplify(PulseFit& fit, std::vector<Pulse>& pulses, double sse) {
  const std::size_t none = pulses.size() + 1;  // pulses only shrink, so this stays out of range
  // The largest pulse that holds q nested in it, or none.
  const auto host_of = [&](std::size_t j) {
    std::size_t host = none;
    for (std::size_t i = 0; i < pulses.size(); ++i) {
      if (i == j || !nests(pulses[i], pulses[j])) continue;
      if (host == none || amplitude(pulses[i]) > amplitude(pulses[host])) host = i;
    }
    return host;
  };
  Cost cost = cost_of(fit, sse, pulses.size());
  std::vector<double> tried;  // onsets of pulses already tried since the last removal
  for (int moves = 0; moves < 2 * static_cast<int>(pulses.size()) + 4; ++moves) {
    std::size_t pick = none, host = none;
    for (std::size_t j = 0; j < pulses.size(); ++j) {
      if (std::find(tried.begin(), tried.end(), pulses[j].onset_s) != tried.end()) continue;
      if (pick != none && amplitude(pulses[j]) >= amplitude(pulses[pick])) continue;
      if (const std::size_t h = host_of(j); h != none) pick = j, host = h;
    }
    if (pick == none) break;
    const Pulse small = pulses[pick];
    tried.push_back(small.onset_s);
    std::vector<Pulse> removed = pulses;
    removed.erase(removed.begin() + static_cast<std::ptrdiff_t>(pick));
    const double from = std::min(small.onset_s, pulses[host].onset_s) - o_.local_refine_s;
    const double to =
        std::max(small.onset_s + small.duration_s, pulses[host].onset_s + pulses[host].duration_s) +
        o_.local_refine_s;
    const Cost removed_cost = penalised_cost(fit, removed, refine(fit, removed, from, to));
    if (decide(removed_cost.with_term >= cost.with_term,
               removed_cost.without_term >= cost.without_term)) {
      continue;
    }
    cost = removed_cost;
    pulses = std::move(removed);
    tried.clear();
  }
  return fit.solve(pulses);  // the fit last solved a candidate, perhaps a refused one
}

}  // namespace chaserig::fitting
