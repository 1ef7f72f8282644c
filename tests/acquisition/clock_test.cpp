// The rig clocks: the manual clock jumps and never goes back; the steady clock is monotonic.
#include "acquisition/clock.hpp"

#include <gtest/gtest.h>

namespace chaserig::acquisition {
namespace {

TEST(ManualClock, JumpsOnSleepAndNeverGoesBack) {
  ManualClock c(5);
  EXPECT_EQ(c.now(), 5);
  c.sleep_until(1'000);
  EXPECT_EQ(c.now(), 1'000);
  c.sleep_until(10);
  EXPECT_EQ(c.now(), 1'000);
  c.advance_by(24);
  EXPECT_EQ(c.now(), 1'024);
  EXPECT_TRUE(c.is_manual());
}

TEST(SteadyClock, IsMonotonic) {
  SteadyClock c;
  const TimeNs a = c.now();
  const TimeNs b = c.now();
  EXPECT_LE(a, b);
  EXPECT_FALSE(c.is_manual());
  c.sleep_until(a - kNsPerSecond);  // in the past: returns at once
}

TEST(Clock, SecondsConversionRoundsToNanoseconds) {
  EXPECT_EQ(ns_from_seconds(1.0 / 240.0), 4'166'667);
  EXPECT_DOUBLE_EQ(seconds_from_ns(1'500'000'000), 1.5);
}

}  // namespace
}  // namespace chaserig::acquisition
