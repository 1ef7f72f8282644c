// The sim: device: samples on the rig clock at its rate, deterministic by seed, reacting to the
// targets it is shown, with occlusions as invalid samples and drops as sequence gaps.
#include <gtest/gtest.h>

#include <cmath>

#include "acquisition/registry.hpp"

namespace chaserig::acquisition {
namespace {

// A feed showing one target at 0.5 s.
class OneTarget : public TargetFeed {
 public:
  void targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) override {
    if (!sent_ && t >= 500'000'000) {
      out.push_back({0, 500'000'000, {0.6, 0.3}});
      sent_ = true;
    }
  }

 private:
  bool sent_ = false;
};

std::vector<Sample> record(const std::string& uri, int n, TargetFeed* feed = nullptr) {
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  ctx.targets = feed;
  ctx.rest_position_m = {0.4, 0.25, 0.0};
  auto src = open_source(uri, ctx);
  src->start(clock.now());
  std::vector<Sample> out;
  Sample s;
  while (static_cast<int>(out.size()) < n) {
    if (src->read(s, 1'000'000'000) == ReadStatus::Ok) out.push_back(s);
  }
  src->stop();
  return out;
}

TEST(SimSource, SamplesAtItsRateOnTheRigClock) {
  const auto s = record("sim:?rate=100&noise_mm=0", 50);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].host_time_ns, static_cast<TimeNs>(i) * 10'000'000);
    EXPECT_EQ(s[i].sequence, i);
    EXPECT_TRUE(s[i].valid);
    EXPECT_DOUBLE_EQ(s[i].position_m[0], 0.4);   // at rest: no target shown
    EXPECT_DOUBLE_EQ(s[i].position_m[2], 0.02);  // hovering 20 mm in front of the screen
  }
}

TEST(SimSource, DeterministicBySeedAndNoiseHasItsStandardDeviation) {
  const auto a = record("sim:?seed=3&noise_mm=2", 2000);
  const auto b = record("sim:?seed=3&noise_mm=2", 2000);
  const auto c = record("sim:?seed=4&noise_mm=2", 2000);
  double sum2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position_m, b[i].position_m);
    sum2 += std::pow(a[i].position_m[0] - 0.4, 2);
  }
  EXPECT_NE(a[10].position_m, c[10].position_m);
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(a.size())), 0.002, 0.0002);
}

TEST(SimSource, ChasesTheShownTarget) {
  OneTarget feed;
  const auto s = record("sim:?rate=200&noise_mm=0", 600, &feed);  // 3 s
  // Still at rest during the reaction time after the 0.5 s onset.
  EXPECT_DOUBLE_EQ(s[130].position_m[0], 0.4);
  // Within the model's goal jitter of the target at the end (c = 5 cm per axis at most).
  EXPECT_NEAR(s.back().position_m[0], 0.6, 0.05 + 1e-9);
  EXPECT_NEAR(s.back().position_m[1], 0.3, 0.05 + 1e-9);
  EXPECT_GT(std::abs(s.back().position_m[0] - 0.4), 0.1);
}

TEST(SimSource, OcclusionsAreInvalidAndDropsAreSequenceGaps) {
  const auto s = record("sim:?dropout=0.05&dropout_ms=20&drop=0.1&seed=5", 3000);
  int invalid = 0, gaps = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    invalid += !s[i].valid;
    if (i && s[i].sequence != s[i - 1].sequence + 1) ++gaps;
  }
  EXPECT_GT(invalid, 100);
  EXPECT_GT(gaps, 100);
  EXPECT_LT(gaps, 600);
}

}  // namespace
}  // namespace chaserig::acquisition
