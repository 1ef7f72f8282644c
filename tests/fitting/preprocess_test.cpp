// Preprocessing: resampling of irregular times, gap bridging versus splitting, the zero-phase
// filter, and clear errors for malformed input.
#include "fitting/preprocess.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "fitting/butterworth.hpp"
#include "fitting/core/random.hpp"

namespace chaserig::fitting {
namespace {

RawTrajectory line(std::size_t n, double rate_hz, double speed_mps) {
  RawTrajectory r;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    r.t_s.push_back(t);
    r.position_m.push_back({speed_mps * t, 0.0, 0.0});
  }
  return r;
}

TEST(Butterworth, UnitGainAtDcAndHalfPowerAtCutoff) {
  const auto sections = butterworth_lowpass(4, 10.0, 240.0);
  ASSERT_EQ(sections.size(), 2u);
  // |H(e^jw)|^2 at the cutoff of one pass is 1/2.
  const auto gain = [&](double f_hz) {
    const double w = 2.0 * std::numbers::pi * f_hz / 240.0;
    double g = 1.0;
    for (const Biquad& s : sections) {
      const std::complex<double> z1 = std::polar(1.0, -w), z2 = z1 * z1;
      g *= std::abs((s.b0 + s.b1 * z1 + s.b2 * z2) / (1.0 + s.a1 * z1 + s.a2 * z2));
    }
    return g;
  };
  EXPECT_NEAR(gain(0.0), 1.0, 1e-12);
  EXPECT_NEAR(gain(10.0), std::sqrt(0.5), 1e-9);
  EXPECT_LT(gain(40.0), 5e-3);  // -24 dB per octave: (10/40)^4 ~ 0.004
}

TEST(Butterworth, FiltfiltIsZeroPhaseAndKeepsRampsAtTheEdges) {
  const auto sections = butterworth_lowpass(4, 10.0, 240.0);
  // A symmetric bump stays symmetric about its centre: no delay.
  std::vector<double> bump(481);
  for (std::size_t i = 0; i < bump.size(); ++i) {
    const double t = (static_cast<double>(i) - 240.0) / 240.0;
    bump[i] = std::exp(-t * t / (2 * 0.05 * 0.05));
  }
  const auto f = filtfilt(sections, bump);
  const auto peak = std::max_element(f.begin(), f.end()) - f.begin();
  EXPECT_EQ(peak, 240);
  for (std::size_t i = 0; i < 240; ++i) EXPECT_NEAR(f[240 - i], f[240 + i], 1e-9);
  // A ramp passes unchanged, right up to both ends (odd padding, steady-state start).
  std::vector<double> ramp(1000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.01 * static_cast<double>(i) + 3.0;
  const auto r = filtfilt(sections, ramp);
  for (std::size_t i = 0; i < ramp.size(); ++i) EXPECT_NEAR(r[i], ramp[i], 1e-6) << i;
}

// The textbook filtfilt: the padded copy filtered section by section, reversed, filtered again.
std::vector<double> padded_filtfilt(const std::vector<Biquad>& sections,
                                    const std::vector<double>& x, std::size_t pad) {
  const std::size_t n = x.size();
  std::vector<double> y;
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
  for (int pass = 0; pass < 2; ++pass) {
    for (const Biquad& s : sections) {
      double z2 = (s.b2 - s.a2) * y[0];
      double z1 = (s.b1 - s.a1) * y[0] + z2;
      for (double& v : y) {
        const double in = v, out = s.b0 * in + z1;
        z1 = s.b1 * in - s.a1 * out + z2;
        z2 = s.b2 * in - s.a2 * out;
        v = out;
      }
    }
    std::reverse(y.begin(), y.end());
  }
  return {y.begin() + static_cast<std::ptrdiff_t>(pad),
          y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

TEST(Butterworth, FiltfiltWithoutAPaddedCopyGivesThePaddedCopysValues) {
  const auto sections = butterworth_lowpass(4, 10.0, 240.0);
  // The pad for 10 Hz at 240 Hz: the slowest pole's decay to 1e-4, plus 8.
  const double slowest = std::max(std::sqrt(sections[0].a2), std::sqrt(sections[1].a2));
  const auto pad = static_cast<std::size_t>(9.2 / -std::log(slowest)) + 8;
  Rng rng(3);
  for (const std::size_t n :
       {std::size_t{2}, std::size_t{3}, std::size_t{17}, pad, pad + 1, std::size_t{1000}}) {
    std::vector<Vec3> x(n);
    std::array<std::vector<double>, 3> axis;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        x[i][k] = rng.normal(0.0, 1.0) + 0.01 * static_cast<double>(i * (k + 1));
        axis[k].push_back(x[i][k]);
      }
    }
    std::vector<Vec3> out(n);
    filtfilt(sections, std::span<const Vec3>(x), std::span<Vec3>(out));
    for (std::size_t k = 0; k < 3; ++k) {
      const std::vector<double> want = padded_filtfilt(sections, axis[k], std::min(n - 1, pad));
      const std::vector<double> one = filtfilt(sections, axis[k]);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(out[i][k], want[i]) << "n " << n << " sample " << i << " axis " << k;
        ASSERT_EQ(one[i], want[i]) << "n " << n << " sample " << i << " axis " << k;
      }
    }
  }
  std::vector<Vec3> x(5), out(4);
  EXPECT_THROW(filtfilt(sections, std::span<const Vec3>(x), std::span<Vec3>(out)),
               std::invalid_argument);
}

TEST(Preprocess, ARecordingHandedOverIsFreedAndGivesTheSameSegments) {
  RawTrajectory r = line(2001, 240.0, 0.3);
  for (std::size_t i = 0; i < r.t_s.size(); ++i) r.position_m[i][1] = std::sin(r.t_s[i]);
  r.valid.assign(r.t_s.size(), true);
  r.valid[700] = false;
  const Preprocessed kept = preprocess(r);
  RawTrajectory handed = r;
  const Preprocessed freed = preprocess(std::move(handed));
  EXPECT_TRUE(handed.t_s.empty() && handed.position_m.empty() && handed.valid.empty());
  ASSERT_EQ(freed.segments.size(), kept.segments.size());
  EXPECT_EQ(freed.warnings, kept.warnings);
  for (std::size_t k = 0; k < kept.segments.size(); ++k) {
    EXPECT_EQ(freed.segments[k].position_m, kept.segments[k].position_m);
    EXPECT_EQ(freed.segments[k].velocity_mps, kept.segments[k].velocity_mps);
  }
}

TEST(Preprocess, ResamplesIrregularTimesToTheirMeanRate) {
  RawTrajectory r = line(501, 250.0, 0.2);  // first and last sample on time
  for (std::size_t i = 1; i < r.t_s.size(); i += 2) r.t_s[i] += 0.0004;  // jitter
  for (std::size_t i = 0; i < r.t_s.size(); ++i) r.position_m[i][0] = 0.2 * r.t_s[i];
  const Preprocessed p = preprocess(r);
  ASSERT_EQ(p.segments.size(), 1u);
  const Segment& s = p.segments[0];
  EXPECT_NEAR(p.sample_rate_hz, 250.0, 0.01);  // steps of 4.4 and 3.6 ms: neither is the median
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.position_m[i][0], 0.2 * s.time_at(i), 1e-12);
    EXPECT_NEAR(s.velocity_mps[i][0], 0.2, 1e-4);
    EXPECT_NEAR(s.speed_mps[i], 0.2, 1e-4);
  }
}

// Times as the recorder writes them, to the microsecond: 1/240 s rounds to 4.167 or 4.166 ms, and
// a grid at 1 / 4.167 ms = 239.98 Hz drifts a sample against them every minute, blending
// neighbours. The rate stays 240 Hz, and the noise estimated from the grid is the tracker's.
TEST(Preprocess, TimesRoundedToTheMicrosecondKeepTheirRateAndNoise) {
  RawTrajectory r = line(240 * 120, 240.0, 0.0);
  Rng rng(11);
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    r.t_s[i] = std::round(r.t_s[i] * 1e6) / 1e6;
    for (double& x : r.position_m[i]) x = 0.3 + rng.normal(0.0, 0.5e-3);
  }
  const Preprocessed p = preprocess(r);
  EXPECT_NEAR(p.sample_rate_hz, 240.0, 240.0 * 1e-6);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_NEAR(estimate_position_noise_m(p.segments[0]), 0.5e-3, 0.02e-3);
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
}

// A coarser clock (milliseconds at 240 Hz: steps of 4 and 5 ms) and a dropped sample: the rate is
// the mean of the regular steps, the dropped sample's double step left out.
TEST(Preprocess, TimesOnAMillisecondClockKeepTheirRate) {
  RawTrajectory r = line(240 * 60, 240.0, 0.1);
  for (double& t : r.t_s) t = std::round(t * 1e3) / 1e3;
  r.t_s.erase(r.t_s.begin() + 1000);
  r.position_m.erase(r.position_m.begin() + 1000);
  const Preprocessed p = preprocess(r);
  EXPECT_NEAR(p.sample_rate_hz, 240.0, 0.01);
  EXPECT_THAT(p.warnings, testing::Contains(testing::HasSubstr("jitter in the sample times")));
}

TEST(Preprocess, BridgesShortGapsAndSplitsAtLongOnes) {
  RawTrajectory r = line(1000, 240.0, 0.1);
  r.valid.assign(r.t_s.size(), true);
  for (std::size_t i = 100; i < 108; ++i) r.valid[i] = false;  // 33 ms: bridged
  for (std::size_t i = 500; i < 530; ++i) r.valid[i] = false;  // 125 ms: split
  const Preprocessed p = preprocess(r);
  ASSERT_EQ(p.segments.size(), 2u);
  EXPECT_NEAR(p.segments[0].end_s(), 499.0 / 240.0, 1e-9);
  EXPECT_NEAR(p.segments[1].t0_s, 530.0 / 240.0, 1e-9);
  EXPECT_NEAR(p.segments[0].position_m[104][0], 0.1 * 104.0 / 240.0, 1e-12);  // interpolated
  EXPECT_THAT(p.warnings, testing::Contains(testing::HasSubstr("split into 2 segments")));
}

TEST(Preprocess, NonFinitePositionsAreMissingSamples) {
  RawTrajectory r = line(500, 240.0, 0.1);
  r.position_m[200][1] = std::numeric_limits<double>::quiet_NaN();
  const Preprocessed p = preprocess(r);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_NEAR(p.segments[0].position_m[200][1], 0.0, 1e-12);
  EXPECT_THAT(p.warnings, testing::Contains(testing::HasSubstr("non-finite")));
}

TEST(Preprocess, MalformedInputGivesClearErrors) {
  RawTrajectory back = line(100, 240.0, 0.1);
  back.t_s[50] = back.t_s[48];
  EXPECT_THAT([&] { preprocess(back); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("time goes backwards at sample 50")));
  RawTrajectory nan_time = line(100, 240.0, 0.1);
  nan_time.t_s[3] = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { preprocess(nan_time); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("not finite")));
  EXPECT_THAT([&] { preprocess(line(20, 240.0, 0.1)); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("too short")));
  EXPECT_THAT([&] { preprocess(RawTrajectory{}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("no samples")));
  RawTrajectory mismatched = line(100, 240.0, 0.1);
  mismatched.position_m.pop_back();
  EXPECT_THROW(preprocess(mismatched), std::invalid_argument);
  RawTrajectory milliseconds = line(100, 240.0, 0.1);
  for (double& t : milliseconds.t_s) t *= 1000.0;
  EXPECT_THAT([&] { preprocess(milliseconds); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("in seconds?")));
  RawTrajectory huge_span = line(100, 240.0, 0.1);
  huge_span.t_s.back() = 1e9;
  PreprocessOptions fine;
  fine.sample_rate_hz = 240.0;
  fine.max_gap_s = 1e12;
  EXPECT_THAT([&] { preprocess(huge_span, fine); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("limit 1e8")));
  PreprocessOptions o;
  o.cutoff_hz = 200.0;
  EXPECT_THAT([&] { preprocess(line(100, 240.0, 0.1), o); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("cutoff")));
}

TEST(Preprocess, EstimatesWhitePositionNoise) {
  RawTrajectory r = line(5000, 240.0, 0.1);
  Rng rng(3);
  for (Vec3& p : r.position_m) {
    for (double& c : p) c += rng.normal(0.0, 0.5e-3);
  }
  const Preprocessed p = preprocess(r);
  EXPECT_NEAR(estimate_position_noise_m(p.segments[0]), 0.5e-3, 0.05e-3);
}

}  // namespace
}  // namespace chaserig::fitting
