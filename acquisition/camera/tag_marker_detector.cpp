// The AprilTag fingertip detector: the region in grey, decoded, the chosen tag's centre.
#include "acquisition/camera/tag_marker_detector.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "acquisition/frame_mapping.hpp"

namespace chaserig::acquisition::camera {
namespace {

double side_of(const std::array<cv::Point2d, 4>& c) {
  double side = 0.0;
  for (int k = 0; k < 4; ++k)
    side += std::hypot(c[k].x - c[(k + 1) % 4].x, c[k].y - c[(k + 1) % 4].y);
  return side / 4.0;
}

}  // namespace

TagMarkerDetector::TagMarkerDetector(const TagMarkerOptions& options)
    : options_(options), detector_(options.detector) {}

std::optional<MarkerHit> TagMarkerDetector::find(const cv::Mat& frame, const cv::Rect& region,
                                                 const SearchHint& hint) {
  const cv::Rect r = region & cv::Rect(0, 0, frame.cols, frame.rows);
  if (r.width < 8 || r.height < 8) return std::nullopt;
  if (frame.channels() == 1) {
    grey_ = frame(r);
  } else {
    cv::cvtColor(frame(r), grey_, cv::COLOR_BGR2GRAY);
  }
  const auto found = detector_.detect(grey_);
  const calibration::TagDetection* best = nullptr;
  double best_score = 0.0;
  for (const auto& t : found) {
    if (options_.id >= 0 && t.id != options_.id) continue;
    const auto score =
        candidate_score(hint, {r.x + t.center_px.x, r.y + t.center_px.y}, side_of(t.corners_px));
    if (score && (!best || *score > best_score)) {
      best = &t;
      best_score = *score;
    }
  }
  if (!best) return std::nullopt;
  MarkerHit hit;
  hit.centre_px = {r.x + best->center_px.x, r.y + best->center_px.y};
  for (int k = 0; k < 4; ++k)
    corners_[k] = {r.x + best->corners_px[k].x, r.y + best->corners_px[k].y};
  hit.size_px = side_of(best->corners_px);
  return hit;
}

std::optional<std::array<double, 4>> tag_orientation(const std::array<cv::Point2d, 4>& c,
                                                     const calibration::CameraModel& camera) {
  // IPPE_SQUARE wants the corners top-left, top-right, bottom-right, bottom-left of a square
  // centred at the origin; libapriltag gives bottom-left, bottom-right, top-right, top-left.
  const std::vector<cv::Point3d> object{
      {-0.5, 0.5, 0}, {0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, -0.5, 0}};
  const std::vector<cv::Point2d> image{c[3], c[2], c[1], c[0]};
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, image, camera.K, camera.dist, rvec, tvec, false,
                    cv::SOLVEPNP_IPPE_SQUARE)) {
    return std::nullopt;
  }
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  // The rotation as a quaternion, by the one conversion the project has: a frame mapping's,
  // applied to the identity.
  FrameMapping rotation;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) rotation.m[r][k] = R(r, k);
    rotation.m[r][3] = 0.0;
  }
  auto q = rotation.orientation({1.0, 0.0, 0.0, 0.0});
  if (q[0] < 0) {
    for (auto& v : q) v = -v;
  }
  return q;
}

}  // namespace chaserig::acquisition::camera
