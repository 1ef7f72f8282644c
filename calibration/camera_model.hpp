// A pinhole camera with OpenCV's 5-coefficient distortion, and its file CAMERA_JSON:
// {"width", "height", "K": [[fx,0,cx],[0,fy,cy],[0,0,1]], "dist": [k1,k2,p1,p2,k3], "rms_px"}.
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/view_coverage.hpp"

namespace chaserig::calibration {

struct CameraModel {
  int width = 0;
  int height = 0;
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Vec<double, 5> dist = cv::Vec<double, 5>::all(0.0);  // k1, k2, p1, p2, k3
  double rms_px = 0.0;  // reprojection RMS of the calibration that produced it
};

// Standard deviations of fx, fy, cx, cy, k1, k2, p1, p2, k3 (the order of kIntrinsicNames); 0 for
// a parameter held fixed.
using IntrinsicsStd = std::array<double, 9>;
inline constexpr std::array<const char*, 9> kIntrinsicNames = {"fx", "fy", "cx", "cy", "k1",
                                                               "k2", "p1", "p2", "k3"};

// What the calibration that produced a camera says of itself, written into CAMERA_JSON as "std"
// {"fx", ...}, "k3_fixed", "coverage" {"grid", "corners", "sparse"} and "warnings" [...]. Reading
// ignores them: they describe the fit, and files written without them are as usable.
struct CameraFitReport {
  IntrinsicsStd std_dev{};
  bool k3_fixed = true;
  ViewCoverage coverage;
  std::vector<std::string> warnings;
};

// Ideal (undistorted) normalised image coordinates (x/z, y/z) of distorted pixels.
std::vector<cv::Point2d> undistort_normalized(const CameraModel& camera,
                                              const std::vector<cv::Point2d>& pixels);

CameraModel read_camera(const std::string& path);  // throws naming the field
CameraModel camera_from_json(const nlohmann::json& json, const std::string& where);
void write_camera(const std::string& path, const CameraModel& camera,
                  const CameraFitReport* report = nullptr);

}  // namespace chaserig::calibration
