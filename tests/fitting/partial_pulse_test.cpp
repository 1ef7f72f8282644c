// Submovements cut off by the start or end of a recording: a synthetic session cut mid-reach at
// both ends keeps the cut reaches as partial pulses with their true timing and size.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fitting/core/statistics.hpp"
#include "fitting/decompose.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

// The fitted submovement nearest in onset to `truth`, or nullptr if none is within 0.1 s.
const Submovement* nearest(const std::vector<Submovement>& found, const PlannedReach& truth) {
  const Submovement* best = nullptr;
  for (const Submovement& m : found) {
    const double d = std::abs(m.onset_s - truth.onset_s);
    if (d < 0.1 && (best == nullptr || d < std::abs(best->onset_s - truth.onset_s))) best = &m;
  }
  return best;
}

struct Errors {
  std::vector<double> onset, duration, amplitude;  // |onset error| (s), relative |errors|
};

void expect_recovered(const Decomposition& d, const PlannedReach& truth, const char* which,
                      int seed, Errors& errors) {
  const Submovement* m = nearest(d.submovements, truth);
  ASSERT_NE(m, nullptr) << which << " reach of seed " << seed << " was dropped";
  const double amplitude = norm(truth.displacement);
  errors.onset.push_back(std::abs(m->onset_s - truth.onset_s));
  errors.duration.push_back(std::abs(m->duration_s - truth.duration_s) / truth.duration_s);
  errors.amplitude.push_back(std::abs(m->amplitude_m - amplitude) / amplitude);
  EXPECT_NEAR(m->onset_s, truth.onset_s, 0.08) << which << ", seed " << seed;
  EXPECT_NEAR(m->duration_s, truth.duration_s, 0.2 * truth.duration_s)
      << which << ", seed " << seed;
  EXPECT_NEAR(m->amplitude_m, amplitude, 0.35 * amplitude) << which << ", seed " << seed;
  // The end a reach cut by the recording's start reaches was recorded, as was the start of one
  // cut by its end: those are anchored to the hand and hold to the millimetre.
  const bool cut_at_start = std::string(which) == "first";
  EXPECT_LT(cut_at_start ? norm(m->end_m() - truth.end()) : norm(m->start_m - truth.start), 0.005)
      << which << ", seed " << seed;
}

TEST(PartialPulse, ReachesCutByTheRecordingsStartAndEndAreFittedNotDropped) {
  Errors errors;
  for (int seed = 1; seed <= 6; ++seed) {
    const auto u_seed = static_cast<std::uint64_t>(seed);
    const synthetic::SyntheticSession s =
        synthetic::simulate_session(ModelParams{}, u_seed, {.duration_s = 20.0});
    const RawTrajectory raw =
        synthetic::sample_trajectory(s, 20.0, {.rate_hz = 240, .noise_m = 0.5e-3, .seed = u_seed});
    // The recording starts in the middle of the first reach of >= 10 cm after 4 s and ends in
    // the middle of the last one ending before 16 s.
    const PlannedReach* first = nullptr;
    const PlannedReach* last = nullptr;
    for (const PlannedReach& r : s.reaches) {
      if (norm(r.displacement) < 0.1) continue;
      if (first == nullptr && r.onset_s > 4.0) first = &r;
      if (r.end_s() < 16.0) last = &r;
    }
    ASSERT_TRUE(first != nullptr && last != nullptr);
    const double from = first->onset_s + 0.5 * first->duration_s;
    const double to = last->onset_s + 0.5 * last->duration_s;
    RawTrajectory cut;
    for (std::size_t i = 0; i < raw.t_s.size(); ++i) {
      if (raw.t_s[i] < from || raw.t_s[i] > to) continue;
      cut.t_s.push_back(raw.t_s[i]);
      cut.position_m.push_back(raw.position_m[i]);
    }
    const Decomposition d = decompose(cut);
    expect_recovered(d, *first, "first", seed, errors);
    expect_recovered(d, *last, "last", seed, errors);
  }
  // Half a bell fixes most cut reaches closely; one overlapped by another reach that also began
  // before the recording is looser (seed 6: onset 73 ms early, amplitude +32 %).
  ASSERT_EQ(errors.onset.size(), 12u);
  EXPECT_LE(median(errors.onset), 0.01);
  EXPECT_LE(median(errors.duration), 0.03);
  EXPECT_LE(median(errors.amplitude), 0.05);
}

}  // namespace
}  // namespace chaserig::fitting
