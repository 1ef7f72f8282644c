// Synthetic chasing sessions with ground truth, for decomposition tests and benchmarks: a random
// target schedule, the causal ChasingSubject, and sampling with Gaussian tracker noise.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "fitting/chasing_subject.hpp"
#include "fitting/preprocess.hpp"

namespace chaserig::fitting::testing {

struct SessionSpec {
  ModelParams params;
  double duration_s = 60.0;
  double rate_hz = 240.0;
  double noise_m = 0.5e-3;  // per axis
  std::uint64_t seed = 1;
};

struct SyntheticSession {
  RawTrajectory raw;
  std::vector<PlannedReach> reaches;  // ground truth
  Vec3 initial_hand{};
};

// The experiment's screen: 0.8856 x 0.4981 m, targets kept 5 cm from the edges, the hand hovering
// 2 cm in front of it; target intervals uniform in [0.1, 1.6] s.
inline SyntheticSession make_session(const SessionSpec& spec) {
  constexpr double kWidth_m = 0.8856, kHeight_m = 0.4981, kMargin_m = 0.05, kHover_m = 0.02;
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> interval(0.1, 1.6);
  std::uniform_real_distribution<double> x(kMargin_m, kWidth_m - kMargin_m);
  std::uniform_real_distribution<double> y(kMargin_m, kHeight_m - kMargin_m);
  std::normal_distribution<double> noise(0.0, spec.noise_m);

  SyntheticSession s;
  s.initial_hand = {0.5 * kWidth_m, 0.5 * kHeight_m, kHover_m};
  ChasingSubject subject(spec.params, spec.seed * 7919 + 1, s.initial_hand);
  subject.on_reach_planned([&](const PlannedReach& r) { s.reaches.push_back(r); });
  int index = 0;
  for (double t = 0.5; t < spec.duration_s; t += interval(rng)) {
    const double px = x(rng), py = y(rng);
    subject.show_target(index++, t, {px, py, kHover_m});
  }
  const auto n = static_cast<std::size_t>(spec.duration_s * spec.rate_hz);
  s.raw.t_s.reserve(n);
  s.raw.position_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / spec.rate_hz;
    Vec3 p = subject.position_at(t);
    for (double& c : p) c += noise(rng);
    s.raw.t_s.push_back(t);
    s.raw.position_m.push_back(p);
  }
  return s;
}

}  // namespace chaserig::fitting::testing
