// An AprilTag worn on the fingertip: libapriltag (through calibration's TagDetector) on the
// searched region; the marker is the tag's centre, where its diagonals cross.
#pragma once

#include <memory>

#include "acquisition/camera/marker_detector.hpp"
#include "calibration/camera_model.hpp"
#include "calibration/tag_detector.hpp"

namespace chaserig::acquisition::camera {

struct TagMarkerOptions {
  calibration::DetectorOptions detector;
  int id = -1;  // the fingertip's tag; -1 takes any tag of the family
};

class TagMarkerDetector final : public MarkerDetector {
 public:
  explicit TagMarkerDetector(const TagMarkerOptions& options);
  std::optional<MarkerHit> find(const cv::Mat& frame, const cv::Rect& region,
                                const SearchHint& hint) override;
  // The corners of the last tag found (full-frame pixels, libapriltag's order), for its pose.
  const std::array<cv::Point2d, 4>& last_corners() const { return corners_; }

 private:
  TagMarkerOptions options_;
  calibration::TagDetector detector_;
  cv::Mat grey_;
  std::array<cv::Point2d, 4> corners_{};
};

// The tag's orientation in the camera frame as a unit quaternion (w, x, y, z), from its corners
// (libapriltag's order) by planar PnP for squares (IPPE); the tag frame has x to the right of
// the upright tag, y up and z out of its face. Its size does not matter for the rotation.
std::optional<std::array<double, 4>> tag_orientation(const std::array<cv::Point2d, 4>& corners,
                                                     const calibration::CameraModel& camera);

}  // namespace chaserig::acquisition::camera
