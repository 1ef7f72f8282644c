// Two calibrated cameras and where the second sits relative to the first: STEREO_JSON, written
// by `chaserig calibrate stereo` ({"left": CAMERA_JSON, "right": CAMERA_JSON, "R": 3x3, "T": [m],
// "rms_px"}, x_right = R x_left + T), and triangulation of one point seen by both.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "calibration/camera_model.hpp"

namespace chaserig::acquisition::stereo {

struct StereoRig {
  calibration::CameraModel left, right;
  nlohmann::json left_json, right_json;  // the CAMERA_JSONs as given, kept in STEREO_JSON
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d T{0, 0, 0};
  double rms_px = 0.0;
};

StereoRig stereo_from_json(const nlohmann::json& json, const std::string& where);  // InputError
StereoRig read_stereo(const std::string& path);
nlohmann::json stereo_to_json(const StereoRig& rig);
void write_stereo(const std::string& path, const StereoRig& rig);  // atomically; OutputError

struct Triangulated {
  std::array<double, 3> point_m;  // in the left camera's frame
  double reprojection_px;         // RMS over both views of the point's reprojection error
};

// The point whose images are `left_px` and `right_px` (distorted pixels, OpenCV's convention):
// linear triangulation (DLT) of the undistorted rays, which for image noise of a fraction of a
// pixel is within a hair of the reprojection optimum; nullopt when it lies behind either camera.
std::optional<Triangulated> triangulate(const StereoRig& rig, cv::Point2d left_px,
                                        cv::Point2d right_px);

}  // namespace chaserig::acquisition::stereo
