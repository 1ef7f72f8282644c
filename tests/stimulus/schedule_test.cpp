// The jump schedule: intervals and positions within their ranges, deterministic by seed, and the
// session length rules for --jumps and --duration.
#include "stimulus/schedule.hpp"

#include <gtest/gtest.h>

namespace chaserig::stimulus {
namespace {

TEST(Schedule, IntervalsAndPositionsStayInRange) {
  calibration::DisplayGeometry d;
  ScheduleOptions o;
  o.seed = 9;
  const auto s = generate_schedule(o, d, 2000, std::nullopt);
  ASSERT_EQ(s.size(), 2000u);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s[i].duration_s, 0.1 - 1e-9);
    EXPECT_LE(s[i].duration_s, 1.6 + 1e-9);
    EXPECT_GE(s[i].x_m, 0.05);
    EXPECT_LE(s[i].x_m, d.width_m - 0.05);
    EXPECT_GE(s[i].y_m, 0.05);
    EXPECT_LE(s[i].y_m, d.height_m - 0.05);
    if (i) {
      EXPECT_NEAR(s[i].onset_s, s[i - 1].onset_s + s[i - 1].duration_s, 1e-9);
    }
    lo = std::min(lo, s[i].duration_s);
    hi = std::max(hi, s[i].duration_s);
  }
  EXPECT_EQ(s[0].onset_s, 0.0);
  EXPECT_LT(lo, 0.12);  // uniform: both ends of the range are reached
  EXPECT_GT(hi, 1.58);
}

TEST(Schedule, DeterministicBySeedWhateverTheLength) {
  calibration::DisplayGeometry d;
  ScheduleOptions o;
  o.seed = 4;
  const auto a = generate_schedule(o, d, std::nullopt, 30.0);
  const auto b = generate_schedule(o, d, std::nullopt, 60.0);
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m);
    EXPECT_EQ(a[i].duration_s, b[i].duration_s);
  }
  o.seed = 5;
  EXPECT_NE(generate_schedule(o, d, std::nullopt, 30.0)[0].x_m, a[0].x_m);
}

// A recorded seed must give the same targets in every build (gcc and libstdc++ here, clang for
// the sanitizer suite, libc++ elsewhere): these values were printed with %.17g from one build and
// are hard-coded, so a change of distribution or draw order shows up as a failure.
TEST(Schedule, FixedSeedGivesFixedTargets) {
  ScheduleOptions o;
  o.seed = 2024;
  const auto s = generate_schedule(o, calibration::DisplayGeometry{}, 4, std::nullopt);
  struct Expected {
    double onset_s, duration_s, x_m, y_m;
  };
  const Expected expected[] = {
      {0, 1.0190269999999999, 0.67432899999999996, 0.15575800000000001},
      {1.0190269999999999, 0.60144600000000004, 0.054865999999999998, 0.10581599999999999},
      {1.6204730000000001, 1.5046759999999999, 0.49529400000000001, 0.14294299999999999},
      {3.125149, 0.90134599999999998, 0.49551000000000001, 0.28991899999999998},
  };
  ASSERT_EQ(s.size(), 4u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].index, static_cast<int>(i));
    EXPECT_EQ(s[i].onset_s, expected[i].onset_s) << i;
    EXPECT_EQ(s[i].duration_s, expected[i].duration_s) << i;
    EXPECT_EQ(s[i].x_m, expected[i].x_m) << i;
    EXPECT_EQ(s[i].y_m, expected[i].y_m) << i;
  }
}

TEST(Schedule, DurationCutsTheLastTarget) {
  const auto s = generate_schedule({}, {}, std::nullopt, 10.0);
  EXPECT_NEAR(schedule_end_s(s), 10.0, 1e-9);
  EXPECT_LT(s.back().onset_s, 10.0);
}

TEST(Schedule, RejectsInconsistentOptions) {
  ScheduleOptions o;
  o.min_interval_s = 2.0;
  EXPECT_THROW(generate_schedule(o, {}, 5, std::nullopt), std::invalid_argument);
  o = {};
  o.margin_m = 0.3;
  EXPECT_THROW(generate_schedule(o, {}, 5, std::nullopt), std::invalid_argument);
  EXPECT_THROW(generate_schedule({}, {}, 5, 10.0), std::invalid_argument);
  EXPECT_THROW(generate_schedule({}, {}, 0, std::nullopt), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::stimulus
