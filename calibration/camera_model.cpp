// Camera file reading/writing and point undistortion.
#include "calibration/camera_model.hpp"

#include <opencv2/calib3d.hpp>

#include "fitting/core/json_file.hpp"

namespace chaserig::calibration {
namespace jf = chaserig::json;

std::vector<cv::Point2d> undistort_normalized(const CameraModel& camera,
                                              const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> out;
  if (pixels.empty()) return out;
  // The default 5 iterations leave sub-pixel errors at the image edges with strong distortion.
  cv::undistortPoints(pixels, out, camera.K, camera.dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  return out;
}

CameraModel read_camera(const std::string& path) {
  return camera_from_json(read_json_file(path), path);
}

CameraModel camera_from_json(const nlohmann::json& json, const std::string& path) {
  CameraModel camera;
  camera.width = jf::integer(jf::member(json, "width", path), path + ": width");
  camera.height = jf::integer(jf::member(json, "height", path), path + ": height");
  if (camera.width <= 0 || camera.height <= 0) {
    throw InputError(path + ": width and height must be positive");
  }
  const auto& k = jf::array(jf::member(json, "K", path), 3, path + ": K");
  for (int r = 0; r < 3; ++r) {
    const std::string at = path + ": K[" + std::to_string(r) + "]";
    jf::array(k[r], 3, at);
    for (int c = 0; c < 3; ++c) {
      camera.K(r, c) = jf::number(k[r][c], at + "[" + std::to_string(c) + "]");
    }
  }
  if (!(camera.K(0, 0) > 0) || !(camera.K(1, 1) > 0) || camera.K(2, 2) != 1.0 ||
      camera.K(1, 0) != 0.0 || camera.K(2, 0) != 0.0 || camera.K(2, 1) != 0.0) {
    throw InputError(path + ": K: expected [[fx,0,cx],[0,fy,cy],[0,0,1]] with fx, fy > 0");
  }
  const auto& dist = jf::array(jf::member(json, "dist", path), 5, path + ": dist");
  for (int i = 0; i < 5; ++i) {
    camera.dist[i] =
        jf::number(dist[static_cast<size_t>(i)], path + ": dist[" + std::to_string(i) + "]");
  }
  camera.rms_px = jf::number(jf::member(json, "rms_px", path), path + ": rms_px");
  return camera;
}

void write_camera(const std::string& path, const CameraModel& camera,
                  const CameraFitReport* report) {
  nlohmann::json k = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) k.push_back({camera.K(r, 0), camera.K(r, 1), camera.K(r, 2)});
  nlohmann::json out = {
      {"width", camera.width},
      {"height", camera.height},
      {"K", k},
      {"dist", {camera.dist[0], camera.dist[1], camera.dist[2], camera.dist[3], camera.dist[4]}},
      {"rms_px", camera.rms_px}};
  if (report != nullptr) {
    nlohmann::json std_dev = nlohmann::json::object();
    for (size_t i = 0; i < kIntrinsicNames.size(); ++i) {
      std_dev[kIntrinsicNames[i]] = report->std_dev[i];
    }
    nlohmann::json corners = nlohmann::json::array();
    for (int r = 0; r < ViewCoverage::kRows; ++r) {
      const auto row = report->coverage.corners.begin() + r * ViewCoverage::kCols;
      corners.push_back(std::vector<int>(row, row + ViewCoverage::kCols));
    }
    out["std"] = std_dev;
    out["k3_fixed"] = report->k3_fixed;
    out["coverage"] = {{"grid", {ViewCoverage::kRows, ViewCoverage::kCols}},
                       {"corners", corners},
                       {"sparse", report->coverage.sparse}};
    out["warnings"] = report->warnings;
  }
  write_json_atomically(path, out);
}

}  // namespace chaserig::calibration
