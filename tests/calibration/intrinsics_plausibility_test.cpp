// The plausibility check passes a real lens and names what is wrong with issue #12's fit (k2 0.70,
// k3 -5.5 for a lens without distortion), an uncertain focal length and an off-centre point.
#include "calibration/intrinsics_plausibility.hpp"

#include <gtest/gtest.h>

namespace chaserig::calibration {
namespace {

CameraModel webcam() {
  CameraModel c;
  c.width = 640;
  c.height = 480;
  c.K = cv::Matx33d(540, 0, 324.5, 0, 536, 235.0, 0, 0, 1);
  c.dist = {-0.24, 0.09, 0.0008, -0.0005, 0.0};
  return c;
}

const IntrinsicsStd kSmallStd = {0.8, 0.8, 0.6, 0.6, 0.002, 0.006, 0.0002, 0.0002, 0.0};

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(IntrinsicsPlausibility, ARealLensWithSmallUncertaintiesPasses) {
  const auto warnings = implausible_intrinsics(webcam(), kSmallStd);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST(IntrinsicsPlausibility, TheIssuesFreeK3FitIsNamed) {
  CameraModel c = webcam();
  c.dist = {0.02, 0.70, 0.0, 0.0, -5.5};
  const auto warnings = implausible_intrinsics(c, kSmallStd);
  ASSERT_FALSE(warnings.empty());
  EXPECT_TRUE(mentions(warnings, "moves the image corners by")) << warnings.front();
  EXPECT_TRUE(mentions(warnings, "k3 -5.500")) << warnings.front();
  EXPECT_TRUE(mentions(warnings, "folds back")) << warnings.front();
}

TEST(IntrinsicsPlausibility, CancellingTermsAreNamed) {
  CameraModel c = webcam();
  // At the corner (r = 0.74) k2 gives +0.59 and k3 -0.59: no net shift, yet fitted to noise.
  c.dist = {0.0, 1.95, 0.0, 0.0, -3.57};
  const auto warnings = implausible_intrinsics(c, kSmallStd);
  EXPECT_TRUE(mentions(warnings, "k2 alone would move the image corners")) << warnings.size();
}

TEST(IntrinsicsPlausibility, UncertainParametersAndAnOffCentrePointAreNamed) {
  IntrinsicsStd std_dev = kSmallStd;
  std_dev[0] = 12.0;  // 2 % of fx
  std_dev[5] = 0.3;   // k2 +- 0.3 moves the corners by 9 %
  CameraModel c = webcam();
  c.K(0, 2) = 420;  // 15 % of the width off centre
  const auto warnings = implausible_intrinsics(c, std_dev);
  EXPECT_TRUE(mentions(warnings, "fx = 540.0 +- 12.0 px")) << warnings.size();
  EXPECT_TRUE(mentions(warnings, "k2 = 0.090 +- 0.300")) << warnings.size();
  EXPECT_TRUE(mentions(warnings, "principal point (420.0, 235.0)")) << warnings.size();
  EXPECT_FALSE(mentions(warnings, "fy ="));
  EXPECT_FALSE(mentions(warnings, "k1 ="));
}

}  // namespace
}  // namespace chaserig::calibration
