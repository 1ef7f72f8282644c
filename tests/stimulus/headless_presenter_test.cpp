// The headless presenter shows each target at its scheduled time, to the event log and to the
// target feed independently, and never early.
#include "stimulus/headless_presenter.hpp"

#include <gtest/gtest.h>

namespace chaserig::stimulus {
namespace {

TEST(HeadlessPresenter, ShowsTargetsAtScheduledTimes) {
  std::vector<ScheduledTarget> s = {
      {0, 0.0, 0.5, 0.1, 0.1}, {1, 0.5, 0.7, 0.2, 0.3}, {2, 1.2, 0.3, 0.4, 0.2}};
  HeadlessPresenter p(s, calibration::DisplayGeometry{});
  const TimeNs t0 = 1'000'000'000;
  p.start(t0);
  std::vector<acquisition::ShownTarget> fed;
  p.targets_shown_until(t0 + 499'999'999, fed);
  ASSERT_EQ(fed.size(), 1u);
  p.targets_shown_until(t0 + 1'200'000'000, fed);
  ASSERT_EQ(fed.size(), 3u);
  EXPECT_EQ(fed[1].onset_ns, t0 + 500'000'000);
  EXPECT_DOUBLE_EQ(fed[2].position_m[0], 0.4);
  const auto onsets = p.take_onsets();
  ASSERT_EQ(onsets.size(), 3u);
  EXPECT_EQ(onsets[2].time_ns, t0 + 1'200'000'000);
  EXPECT_FALSE(onsets[0].frame.has_value());
  EXPECT_NEAR(onsets[1].px_x, 0.2 / 0.8856 * 1920, 1e-9);
  EXPECT_TRUE(p.take_onsets().empty());
}

}  // namespace
}  // namespace chaserig::stimulus
