// The decomposition benchmarks' conditions (parameter sets, tracker rates and noise) and the
// issue's floors a session is judged by, with the Cramér-Rao ceiling of its duration R^2.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "fitting/submovement_uncertainty.hpp"
#include "tests/fitting/decomposition_score.hpp"
#include "tests/fitting/parameter_sets.hpp"

namespace chaserig::fitting::testing {

struct Condition {
  std::string name;
  ModelParams params;
  double rate_hz, noise_m;
};

// The benchmarks' subjects (order t_reaction, a, b, eps_reach, h, c, d): the paper's, three
// others, and corners of the range labs report (a 0.2-0.6 s/m, b 0.2-0.45 s, eps_reach 0.05-0.15
// s): quick and sluggish subjects and the two mixed corners, steep and flat. They are not the
// model-recovery tests' sets (parameter_sets.hpp: "fast-precise" there is another subject than
// fast here), which are chosen so that every model parameter can be recovered.
namespace subjects {
using synthetic::model_params;
inline ModelParams paper() { return {}; }
inline ModelParams fast() { return model_params(0.12, 0.30, 0.25, 0.06, 0.3, 0.03, 0.05); }
inline ModelParams slow() { return model_params(0.22, 0.60, 0.45, 0.20, 0.6, 0.08, 0.10); }
inline ModelParams precise() { return model_params(0.18, 0.45, 0.30, 0.10, 0.2, 0.02, 0.04); }
inline ModelParams quick() { return model_params(0.15, 0.20, 0.20, 0.05, 0.3, 0.03, 0.05); }
inline ModelParams sluggish() { return model_params(0.20, 0.60, 0.45, 0.15, 0.4, 0.05, 0.08); }
inline ModelParams steep() { return model_params(0.18, 0.60, 0.20, 0.05, 0.3, 0.03, 0.05); }
inline ModelParams flat() { return model_params(0.18, 0.20, 0.45, 0.15, 0.4, 0.05, 0.08); }
}  // namespace subjects

// The four parameter sets at four trackers, and the corners at 240 Hz, with quick also at 360 Hz
// and sluggish at 100 Hz.
inline std::vector<Condition> accuracy_conditions() {
  const ModelParams paper = subjects::paper(), fast = subjects::fast(), slow = subjects::slow(),
                    precise = subjects::precise(), quick = subjects::quick(),
                    sluggish = subjects::sluggish(), steep = subjects::steep(),
                    flat = subjects::flat();
  return {
      {"paper 240Hz 0.5mm", paper, 240, 0.5e-3}, {"fast 240Hz 0.5mm", fast, 240, 0.5e-3},
      {"slow 240Hz 0.5mm", slow, 240, 0.5e-3},   {"precise 240Hz 0.5mm", precise, 240, 0.5e-3},
      {"paper 120Hz 1mm", paper, 120, 1e-3},     {"fast 120Hz 1mm", fast, 120, 1e-3},
      {"paper 250Hz 0.3mm", paper, 250, 0.3e-3}, {"slow 250Hz 0.3mm", slow, 250, 0.3e-3},
      {"quick 240Hz 0.5mm", quick, 240, 0.5e-3}, {"sluggish 240Hz 0.5mm", sluggish, 240, 0.5e-3},
      {"steep 240Hz 0.5mm", steep, 240, 0.5e-3}, {"flat 240Hz 0.5mm", flat, 240, 0.5e-3},
      {"quick 360Hz 0.5mm", quick, 360, 0.5e-3}, {"sluggish 100Hz 0.5mm", sluggish, 100, 0.5e-3},
  };
}

// The duration R^2 an unbiased fit at the Cramér-Rao bound would reach on a session: 1 - the sum
// of the bound's duration variances over the spread of the true durations (the scored reaches of
// at least 1 cm), from the true submovements and the tracker's noise.
inline double duration_r2_ceiling(const std::vector<Submovement>& truth, double duration_s,
                                  double rate_hz, double noise_m, const ScoreOptions& so) {
  Segment grid;
  grid.dt_s = 1.0 / rate_hz;
  grid.position_m.resize(static_cast<std::size_t>(duration_s * rate_hz));
  const std::vector<StandardErrors> crb = cramer_rao_bound(grid, truth, noise_m);
  std::vector<double> d, var;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Submovement& m = truth[k];
    if (m.amplitude_m < so.min_amplitude_m || m.onset_s < so.begin_s || m.onset_s >= so.end_s ||
        !std::isfinite(crb[k].duration_s)) {
      continue;
    }
    d.push_back(m.duration_s);
    var.push_back(crb[k].duration_s * crb[k].duration_s);
  }
  double mean = 0.0, tot = 0.0, err = 0.0;
  for (double x : d) mean += x / static_cast<double>(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    tot += (d[i] - mean) * (d[i] - mean);
    err += var[i];
  }
  return tot > 0.0 ? 1.0 - err / tot : 0.0;
}

// The floors for one session: F1 0.99, duration R^2 0.98, amplitude 0.99, speed 0.999 on
// trackers of at most 0.5 mm noise; duration R^2 within 0.01 of the session's CRB on the 1 mm ones.
// A count of such seeds moves less with the search's chaos than the worst seed does.
inline bool short_of_floors(const ScoreTally& t, double ceiling, double noise_m) {
  if (noise_m > 0.75e-3) return ceiling - ScoreTally::r2(t.duration) > 0.01;
  return t.f1() < 0.99 || ScoreTally::r2(t.duration) < 0.98 || ScoreTally::r2(t.amplitude) < 0.99 ||
         ScoreTally::r2(t.speed) < 0.999;
}

}  // namespace chaserig::fitting::testing
