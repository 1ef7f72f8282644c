// The truth-started maximum-likelihood refit of each true submovement (truth_started_fit.hpp):
// the benchmarks' ceiling beside the Cramér-Rao bound, for seeds where that bound is optimistic.
#include "truth_started_fit.hpp"

#include <algorithm>
#include <cmath>

#include "fitting/pulse_fit.hpp"

namespace chaserig::fitting::testing {

std::vector<Submovement> truth_started_fit(const RawTrajectory& raw,
                                           const std::vector<Submovement>& truth, double margin_s) {
  std::vector<Submovement> out = truth;
  if (raw.t_s.size() < 2) return out;
  // The simulator samples a uniform grid; its step is the one the pulses are sampled on.
  const double dt_s = (raw.t_s.back() - raw.t_s.front()) / static_cast<double>(raw.t_s.size() - 1);
  PulseFitConfig config;
  config.basis = PulseBasis::Position;
  config.constant_term = true;
  // Bounds wide enough never to bind at the truth: the ceiling is of the data, not of a search's
  // limits.
  config.min_duration_s = 0.02;
  config.max_duration_s = 3.0;
  config.min_spacing_s = 0.0;
  config.max_iterations = 300;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double from_s = truth[k].onset_s - margin_s, to_s = truth[k].end_s() + margin_s;
    const auto first = static_cast<std::size_t>(
        std::lower_bound(raw.t_s.begin(), raw.t_s.end(), from_s) - raw.t_s.begin());
    std::vector<double> y;
    for (std::size_t i = first; i < raw.t_s.size() && raw.t_s[i] <= to_s; ++i) {
      y.insert(y.end(), raw.position_m[i].begin(), raw.position_m[i].end());
    }
    if (y.size() < 30) continue;
    PulseFit fit(raw.t_s[first], dt_s, std::move(y), config);
    std::vector<Pulse> pulses;
    std::size_t self = 0;
    for (std::size_t q = 0; q < truth.size(); ++q) {
      if (truth[q].onset_s >= to_s || truth[q].end_s() <= from_s) continue;
      if (q == k) self = pulses.size();
      pulses.push_back({.onset_s = truth[q].onset_s, .duration_s = truth[q].duration_s});
    }
    // refine() keeps the pulses in onset order, which the truth already is: `self` stays.
    fit.refine(pulses, truth[k].onset_s, truth[k].end_s());
    const Pulse& p = pulses[self];
    Submovement& m = out[k];
    m.onset_s = p.onset_s;
    m.duration_s = p.duration_s;
    m.displacement_m = Vec3{{p.coef[0], p.coef[1], p.coef[2]}};
    m.amplitude_m = norm(m.displacement_m);
    m.peak_speed_mps = 1.875 * m.amplitude_m / m.duration_s;
  }
  return out;
}

}  // namespace chaserig::fitting::testing
