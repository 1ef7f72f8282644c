// Matches detections to the layout, solves IPPE + Levenberg-Marquardt PnP with the camera's
// distortion, drops outlier tags once, and measures residuals on the screen plane.
#include "calibration/screen_pose.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "fitting/core/statistics.hpp"

namespace chaserig::calibration {
namespace {

struct Match {
  int id;
  std::array<cv::Point2d, 4> pixels;
  std::array<Point2, 4> screen_m;
};

// "0-39 41 50-52": runs of consecutive ids collapsed, so a whole grid stays one short line.
std::string id_list(const std::set<int>& ids) {
  std::string out;
  for (auto it = ids.begin(); it != ids.end();) {
    const int first = *it;
    int last = first;
    while (++it != ids.end() && *it == last + 1) ++last;
    out += (out.empty() ? "" : " ") + std::to_string(first);
    if (last > first) out += "-" + std::to_string(last);
  }
  return out;
}

Eigen::Matrix4d solve(const CameraModel& camera, const std::vector<Match>& matches) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const auto& m : matches) {
    for (size_t k = 0; k < 4; ++k) {
      object.emplace_back(m.screen_m[k][0], m.screen_m[k][1], 0.0);
      image.push_back(m.pixels[k]);
    }
  }
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image, camera.K, camera.dist, rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
    throw std::runtime_error("screen pose: PnP found no solution");
  }
  cv::solvePnPRefineLM(object, image, camera.K, camera.dist, rvec, tvec);
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix4d T_camera_from_screen = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T_camera_from_screen(r, c) = R(r, c);
    T_camera_from_screen(r, 3) = tvec.at<double>(r);
  }
  return T_camera_from_screen.inverse();
}

// Largest corner residual of each match, and all corner residuals.
std::vector<double> corner_residuals_mm(const CameraModel& camera, const Eigen::Matrix4d& T,
                                        const std::vector<Match>& matches) {
  std::vector<cv::Point2d> pixels;
  for (const auto& m : matches) pixels.insert(pixels.end(), m.pixels.begin(), m.pixels.end());
  const auto hits = rays_on_screen(camera, T, pixels);
  std::vector<double> out;
  for (size_t i = 0; i < hits.size(); ++i) {
    const auto& want = matches[i / 4].screen_m[i % 4];
    out.push_back(1e3 * std::hypot(hits[i][0] - want[0], hits[i][1] - want[1]));
  }
  return out;
}

}  // namespace

std::vector<Point2> rays_on_screen(const CameraModel& camera,
                                   const Eigen::Matrix4d& T_screen_from_camera,
                                   const std::vector<cv::Point2d>& pixels) {
  const Eigen::Matrix3d R = T_screen_from_camera.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = T_screen_from_camera.topRightCorner<3, 1>();
  std::vector<Point2> out;
  for (const auto& n : undistort_normalized(camera, pixels)) {
    const Eigen::Vector3d dir = R * Eigen::Vector3d(n.x, n.y, 1.0);
    const double s = -origin.z() / dir.z();
    out.push_back({origin.x() + s * dir.x(), origin.y() + s * dir.y()});
  }
  return out;
}

ScreenPose estimate_screen_pose(const CameraModel& camera, const PatternLayout& layout,
                                const std::vector<std::vector<TagDetection>>& views,
                                const ScreenPoseOptions& options) {
  std::vector<Match> matches;
  std::set<int> unknown;
  for (const auto& view : views) {
    for (const auto& det : view) {
      const TagPlacement* tag = layout.find(det.id);
      if (tag == nullptr) {
        unknown.insert(det.id);
        continue;
      }
      matches.push_back({det.id, det.corners_px, tag->corners_m});
    }
  }
  if (!unknown.empty()) {
    std::set<int> known;
    for (const auto& tag : layout.tags) known.insert(tag.id);
    throw std::runtime_error("screen pose: detected tag ids " + id_list(unknown) +
                             " are not in the layout (ids " + id_list(known) +
                             "): is the layout file the pattern on screen?");
  }
  if (static_cast<int>(matches.size()) < options.min_tags) {
    throw std::runtime_error("screen pose: " + std::to_string(matches.size()) +
                             " layout tags detected, need at least " +
                             std::to_string(options.min_tags));
  }

  ScreenPose out;
  out.T_screen_from_camera = solve(camera, matches);
  auto residuals = corner_residuals_mm(camera, out.T_screen_from_camera, matches);
  const double limit_mm = std::max(options.tag_outlier_mm, 5.0 * median(residuals));
  std::vector<Match> kept;
  for (size_t i = 0; i < matches.size(); ++i) {
    const double worst = *std::max_element(residuals.begin() + static_cast<long>(4 * i),
                                           residuals.begin() + static_cast<long>(4 * i + 4));
    if (worst > limit_mm) {
      out.dropped_tag_ids.push_back(matches[i].id);
    } else {
      kept.push_back(matches[i]);
    }
  }
  if (!out.dropped_tag_ids.empty()) {
    if (static_cast<int>(kept.size()) < options.min_tags) {
      throw std::runtime_error("screen pose: only " + std::to_string(kept.size()) +
                               " tags agree with one pose, need at least " +
                               std::to_string(options.min_tags));
    }
    out.T_screen_from_camera = solve(camera, kept);
    residuals = corner_residuals_mm(camera, out.T_screen_from_camera, kept);
  }
  out.residuals_mm = residuals;
  out.corners_used = static_cast<int>(residuals.size());
  double sum_sq = 0.0;
  for (double r : residuals) sum_sq += r * r;
  out.rms_mm = std::sqrt(sum_sq / static_cast<double>(residuals.size()));
  out.distance_m = std::abs(out.T_screen_from_camera(2, 3));
  return out;
}

}  // namespace chaserig::calibration
