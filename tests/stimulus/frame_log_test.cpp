// Frame-interval statistics: measured refresh from the median, drops over 1.5 periods.
#include "stimulus/frame_log.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "stimulus/colour.hpp"

namespace chaserig::stimulus {
namespace {

TEST(FrameLog, CountsDroppedFramesAgainstTheNominalPeriod) {
  FrameLog log(100.0);
  const std::vector<acquisition::TimeNs> t = {0,          10'000'000, 20'000'000, 30'000'000,
                                              44'000'000, 54'000'000, 80'000'000};
  for (std::size_t k = 0; k < t.size(); ++k) log.add({t[k], static_cast<std::int64_t>(k)});
  // 14 ms is under 1.5 periods (not a drop); 26 ms skipped about 2 frames (lround(2.6) - 1).
  EXPECT_EQ(log.long_intervals(), 1);
  EXPECT_EQ(log.dropped_frames(), 2);
  EXPECT_NEAR(log.measured_refresh_hz(), 100.0, 1e-9);
  EXPECT_NEAR(log.summary()["FrameInterval_ms"]["Max"].get<double>(), 26.0, 1e-9);
}

TEST(FrameLog, UnknownNominalRateFallsBackToTheMeasuredOne) {
  FrameLog log;
  for (int k = 0; k < 10; ++k) log.add({k * 20'000'000LL + (k > 6 ? 40'000'000 : 0), k});
  EXPECT_NEAR(log.measured_refresh_hz(), 50.0, 1e-9);
  EXPECT_EQ(log.dropped_frames(), 2);
  FrameLog empty;
  EXPECT_EQ(empty.measured_refresh_hz(), 0.0);
  EXPECT_EQ(empty.dropped_frames(), 0);
}

TEST(Colour, ParsesHexAndNamesAndRefusesTheRest) {
  EXPECT_EQ(parse_colour("#ff8000", "--x"), (Rgb{255, 128, 0}));
  EXPECT_EQ(parse_colour("White", "--x"), (Rgb{255, 255, 255}));
  EXPECT_THROW(parse_colour("#ff80", "--target-colour"), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::stimulus
