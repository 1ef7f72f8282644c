// Umeyama registration with known transforms, noise and outliers; refusals; the point table and
// the still-window average used by live point capture.
#include "calibration/point_registration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "calibration/calibration_file.hpp"
#include "calibration/point_table.hpp"
#include "calibration/still_window.hpp"
#include "fitting/core/random.hpp"

namespace chaserig::calibration {
namespace {

Eigen::Matrix4d known_transform(double scale) {
  Eigen::Affine3d a = Eigen::Translation3d(0.41, -0.12, 0.9) *
                      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1.0, 0.4).normalized());
  Eigen::Matrix4d T = a.matrix();
  T.topLeftCorner<3, 3>() *= scale;
  return T;
}

// The largest distance between where `fit` and `truth` put the capture points, mm.
double mapping_error_mm(const Eigen::Matrix4d& fit, const Eigen::Matrix4d& truth,
                        const std::vector<PointPair>& pairs) {
  double worst = 0.0;
  for (const auto& p : pairs) {
    worst = std::max(worst, 1e3 * norm(apply(fit, p.capture_m) - apply(truth, p.capture_m)));
  }
  return worst;
}

// `n` screen points on a 0.8 x 0.45 m area (with some depth), seen by a capture system whose frame
// is T^-1 of the screen's, with Gaussian noise of `noise_mm` per axis.
std::vector<PointPair> make_pairs(const Eigen::Matrix4d& T, int n, double noise_mm, unsigned seed) {
  Rng rng(seed);
  const auto noise = [&] { return rng.normal(0.0, noise_mm * 1e-3); };
  const Eigen::Matrix4d inv = T.inverse();
  std::vector<PointPair> pairs;
  for (int i = 0; i < n; ++i) {
    // One draw per statement: the order of function arguments is up to the compiler.
    const double x = rng.uniform(0.0, 0.8), y = rng.uniform(0.0, 0.45), z = rng.uniform(0.0, 0.05);
    const Eigen::Vector4d screen(x, y, z, 1.0);
    Eigen::Vector4d capture = inv * screen;
    pairs.push_back({{capture.x() + noise(), capture.y() + noise(), capture.z() + noise()},
                     {screen.x(), screen.y(), screen.z()}});
  }
  return pairs;
}

TEST(Umeyama, RecoversAnExactRigidTransform) {
  const Eigen::Matrix4d T = known_transform(1.0);
  const Eigen::Matrix4d fit = umeyama(make_pairs(T, 9, 0.0, 1), false);
  EXPECT_LT((fit - T).norm(), 1e-9);
}

TEST(Umeyama, RecoversScaleWhenAsked) {
  const Eigen::Matrix4d T = known_transform(1e-3);  // a capture system reporting millimetres
  const auto reg = register_points(make_pairs(T, 12, 0.0, 2), {.with_scale = true});
  EXPECT_TRUE(reg.accepted) << reg.refusal;
  EXPECT_NEAR(reg.scale, 1e-3, 1e-12);
  EXPECT_LT((reg.T_screen_from_capture - T).norm(), 1e-9);
}

TEST(Registration, NoisyPointsGiveResidualsAtTheNoiseLevel) {
  const Eigen::Matrix4d T = known_transform(1.0);
  const auto reg = register_points(make_pairs(T, 25, 1.0, 3));
  EXPECT_TRUE(reg.accepted) << reg.refusal;
  EXPECT_EQ(reg.inlier_count, 25);
  EXPECT_GT(reg.rms_mm, 1.0);  // sqrt(3) mm expected, less the fit's degrees of freedom
  EXPECT_LT(reg.rms_mm, 2.2);
  // The fit's own error is about sigma sqrt(6 / n) ~ 0.5 mm, and this is its worst point of 25 in
  // 3-D: over seeds 1-30 it measured 0.31-1.57 mm (median 0.9), seed 3 being the worst.
  EXPECT_LT(mapping_error_mm(reg.T_screen_from_capture, T, make_pairs(T, 25, 1.0, 3)), 1.8);
  EXPECT_EQ(reg.residuals_mm.size(), 25u);
}

TEST(Registration, RejectsOutliersAndKeepsTheTrueFit) {
  const Eigen::Matrix4d T = known_transform(1.0);
  auto pairs = make_pairs(T, 20, 0.5, 4);
  pairs[2].capture_m[0] += 0.08;  // 8 cm off: a mis-touched target
  pairs[11].capture_m[1] -= 0.05;
  pairs[17].capture_m[2] += 0.03;
  const auto reg = register_points(pairs);
  EXPECT_TRUE(reg.accepted) << reg.refusal;
  EXPECT_EQ(reg.inlier_count, 17);
  EXPECT_FALSE(reg.inlier[2]);
  EXPECT_FALSE(reg.inlier[11]);
  EXPECT_FALSE(reg.inlier[17]);
  EXPECT_GT(reg.residuals_mm[2], 50.0);
  EXPECT_LT(reg.rms_mm, 1.2);
  EXPECT_LT(mapping_error_mm(reg.T_screen_from_capture, T, pairs), 0.6);
}

TEST(Registration, RefusesAFitOverTheRmsLimit) {
  const auto reg = register_points(make_pairs(known_transform(1.0), 15, 4.0, 5),
                                   {.inlier_mm = 50.0, .max_rms_mm = 5.0});
  EXPECT_FALSE(reg.accepted);
  EXPECT_NE(reg.refusal.find("over the 5 mm limit"), std::string::npos) << reg.refusal;
}

TEST(Registration, RefusesWhenMostPointsDisagree) {
  auto pairs = make_pairs(known_transform(1.0), 8, 0.0, 6);
  Rng rng(7);
  const auto u = [&] { return rng.uniform(-0.3, 0.3); };
  for (size_t i = 0; i < 5; ++i) pairs[i].capture_m = {u(), u(), u()};
  const auto reg = register_points(pairs);
  EXPECT_FALSE(reg.accepted);
  EXPECT_NE(reg.refusal.find("agree"), std::string::npos) << reg.refusal;
}

TEST(Registration, RefusesTooFewOrCollinearPoints) {
  const auto pairs = make_pairs(known_transform(1.0), 2, 0.0, 8);
  EXPECT_THROW(register_points(pairs), std::invalid_argument);
  std::vector<PointPair> line;
  for (int i = 0; i < 6; ++i) {
    const double s = 0.1 * i;
    line.push_back({{s, 2 * s, 0.1}, {s, s, 0.0}});
  }
  try {
    register_points(line);
    ADD_FAILURE() << "collinear points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
  }
}

TEST(PointTable, ReadsCommaTabAndSpaceSeparatedPairsAndNamesBadLines) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "chaserig_points.csv").string();
  std::ofstream(path) << "capture_x,capture_y,capture_z,screen_x,screen_y,screen_z\n"
                         "# a comment\n"
                         "0.1,0.2,0.3,0.4,0.5,0.6\n"
                         "1\t2\t3\t4\t5\t6\n"
                         "\n"
                         "-1e-3 2 3 4 5 6\n";
  const auto pairs = read_point_table(path);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].capture_m, (Vec3{0.1, 0.2, 0.3}));
  EXPECT_EQ(pairs[1].screen_m, (Vec3{4, 5, 6}));
  EXPECT_EQ(pairs[2].capture_m[0], -1e-3);
  std::ofstream(path) << "0.1,0.2,0.3,0.4,0.5\n";
  EXPECT_THROW(read_point_table(path), std::runtime_error);
  std::ofstream(path) << "0.1,0.2,0.3,0.4,0.5,0.6\n0.1,x,0.3,0.4,0.5,0.6\n";
  try {
    read_point_table(path);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2: 'x'"), std::string::npos) << e.what();
  }
}

std::vector<TimedPoint> held_point(int n, double period_s, double jitter_mm) {
  Rng rng(9);
  const auto u = [&] { return rng.uniform(-jitter_mm * 1e-3, jitter_mm * 1e-3); };
  std::vector<TimedPoint> out;
  for (int i = 0; i < n; ++i) {
    out.push_back({static_cast<int64_t>(i * period_s * 1e9), {0.3 + u(), 0.2 + u(), 0.05 + u()}});
  }
  return out;
}

TEST(StillWindow, AveragesTheTrailingWindowOnceHeldLongEnough) {
  const auto samples = held_point(100, 0.01, 0.5);                        // 1 s at 100 Hz, +-0.5 mm
  EXPECT_FALSE(still_average(std::span(samples).first(40)).has_value());  // 0.39 s < 0.5 s
  const auto still = still_average(samples);
  ASSERT_TRUE(still.has_value());
  EXPECT_EQ(still->samples, 51);
  EXPECT_NEAR(still->mean_m[0], 0.3, 3e-4);
  EXPECT_LT(still->spread_mm, 1.0);
}

TEST(StillWindow, RejectsMovingOrLostSamples) {
  auto moving = held_point(100, 0.01, 0.0);
  for (size_t i = 0; i < moving.size(); ++i)
    moving[i].position_m[0] += 0.01 * static_cast<double>(i) * 1e-3 * 100;
  EXPECT_FALSE(still_average(moving).has_value());
  auto lost = held_point(100, 0.01, 0.2);
  lost[90].position_m[1] = std::nan("");
  EXPECT_FALSE(still_average(lost).has_value());
  EXPECT_FALSE(still_average({}).has_value());
}

TEST(Apply, MapsCapturePointsThroughTheTransform) {
  const Eigen::Matrix4d T = known_transform(1.0);
  const Eigen::Vector4d p(0.1, -0.2, 0.3, 1.0);
  const Eigen::Vector4d q = T * p;
  const Vec3 out = apply(T, {0.1, -0.2, 0.3});
  EXPECT_NEAR(out[0], q.x(), 1e-15);
  EXPECT_NEAR(out[1], q.y(), 1e-15);
  EXPECT_NEAR(out[2], q.z(), 1e-15);
}

}  // namespace
}  // namespace chaserig::calibration
