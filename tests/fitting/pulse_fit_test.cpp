// PulseFit's refinement on a signal with a known answer: run to convergence it recovers the
// pulses' timings (beside an offset too), and its converged_gain test stops it as soon as a step
// gains less than that.
#include "fitting/pulse_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace chaserig::fitting {
namespace {

// The minimum-jerk velocity bell of area 1.
double bell(double t_s, double onset_s, double duration_s) {
  const double u = (t_s - onset_s) / duration_s;
  if (u <= 0.0 || u >= 1.0) return 0.0;
  return 30.0 * u * u * (1.0 - u) * (1.0 - u) / duration_s;
}

struct TwoReaches {
  static constexpr double kDt = 1.0 / 240.0;
  PulseFitConfig config;
  std::vector<double> y;
  std::vector<Pulse> start;
  TwoReaches() {
    config.channels = 1;
    for (int i = 0; i < 480; ++i) {
      const double t = i * kDt;
      y.push_back(0.3 * bell(t, 0.4, 0.5) + 0.2 * bell(t, 0.7, 0.6));
    }
    start.resize(2);
    start[0].onset_s = 0.35;
    start[0].duration_s = 0.6;
    start[1].onset_s = 0.8;
    start[1].duration_s = 0.5;
  }
};

// Refines the two reaches on `fit` from their start and checks it finds their timings.
std::vector<Pulse> expect_timings_recovered(const TwoReaches& r, PulseFit& fit) {
  std::vector<Pulse> p = r.start;
  const double sse = fit.refine(p);
  double energy = 0.0;
  for (double v : r.y) energy += v * v;
  EXPECT_LT(sse, 1e-9 * energy);
  if (p.size() != 2) {
    ADD_FAILURE() << p.size() << " pulses, not 2";
    return p;
  }
  EXPECT_NEAR(p[0].onset_s, 0.4, 1e-4);
  EXPECT_NEAR(p[0].duration_s, 0.5, 1e-4);
  EXPECT_NEAR(p[1].onset_s, 0.7, 1e-4);
  EXPECT_NEAR(p[1].duration_s, 0.6, 1e-4);
  return p;
}

TEST(PulseFit, RefineRecoversTheTimingsOfOverlappingPulses) {
  const TwoReaches r;
  PulseFit fit(0.0, TwoReaches::kDt, r.y, r.config);
  const std::vector<Pulse> p = expect_timings_recovered(r, fit);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].coef[0], 0.3, 1e-4);
}

// A velocity fit may carry a constant column too (a signal's offset): the derivatives' products
// with its constant tail come from their own prefix sums, which such a fit must keep.
TEST(PulseFit, RefineRecoversTheTimingsBesideAConstantOffset) {
  TwoReaches r;
  for (double& v : r.y) v += 0.05;
  r.config.constant_term = true;
  PulseFit fit(0.0, TwoReaches::kDt, r.y, r.config);
  expect_timings_recovered(r, fit);
  EXPECT_NEAR(fit.constant()[0], 0.05, 1e-6);
}

TEST(PulseFit, RefineStopsWhenAStepGainsLessThanTheConvergedGain) {
  TwoReaches r;
  PulseFit full(0.0, TwoReaches::kDt, r.y, r.config);
  std::vector<Pulse> converged = r.start;
  const double full_sse = full.refine(converged);
  std::vector<Pulse> initial = r.start;
  const double start_sse = full.solve(initial);
  // Every step gains less than this: the refinement stops after its first accepted step.
  r.config.converged_gain = start_sse;
  PulseFit early(0.0, TwoReaches::kDt, r.y, r.config);
  std::vector<Pulse> stopped = r.start;
  const double early_sse = early.refine(stopped);
  EXPECT_LT(early_sse, start_sse);
  EXPECT_GT(early_sse, 100.0 * full_sse + 1e-12);
  EXPECT_GT(std::abs(stopped[0].onset_s - converged[0].onset_s) +
                std::abs(stopped[1].onset_s - converged[1].onset_s),
            1e-4);
}

}  // namespace
}  // namespace chaserig::fitting
