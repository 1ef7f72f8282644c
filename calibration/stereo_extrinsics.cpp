// Stereo extrinsics: the board corners both cameras saw, then cv::stereoCalibrate.
#include "calibration/stereo_extrinsics.hpp"

#include <map>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace chaserig::calibration {

StereoExtrinsics calibrate_stereo(const PatternLayout& board, const CameraModel& left,
                                  const CameraModel& right,
                                  const std::vector<std::vector<TagDetection>>& left_views,
                                  const std::vector<std::vector<TagDetection>>& right_views) {
  if (left_views.size() != right_views.size()) {
    throw std::invalid_argument("stereo calibration: " + std::to_string(left_views.size()) +
                                " left images but " + std::to_string(right_views.size()) +
                                " right ones: give them in pairs");
  }
  StereoExtrinsics out;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_l, image_r;
  for (std::size_t i = 0; i < left_views.size(); ++i) {
    std::map<int, const TagDetection*> seen_right;
    for (const auto& d : right_views[i]) seen_right[d.id] = &d;
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> il, ir;
    for (const auto& d : left_views[i]) {
      const TagPlacement* tag = board.find(d.id);
      const auto r = seen_right.find(d.id);
      if (tag == nullptr || r == seen_right.end()) continue;
      for (std::size_t k = 0; k < 4; ++k) {
        obj.emplace_back(static_cast<float>(tag->corners_m[k][0]),
                         static_cast<float>(tag->corners_m[k][1]), 0.0f);
        il.emplace_back(static_cast<float>(d.corners_px[k].x),
                        static_cast<float>(d.corners_px[k].y));
        ir.emplace_back(static_cast<float>(r->second->corners_px[k].x),
                        static_cast<float>(r->second->corners_px[k].y));
      }
    }
    if (obj.size() < 16) {
      out.pairs_skipped.push_back(static_cast<int>(i));
      continue;
    }
    out.pairs_used.push_back(static_cast<int>(i));
    object.push_back(std::move(obj));
    image_l.push_back(std::move(il));
    image_r.push_back(std::move(ir));
  }
  if (object.size() < 3) {
    throw std::runtime_error("stereo calibration: " + std::to_string(object.size()) +
                             " pairs show at least 4 board tags in both images; need at least 3");
  }
  cv::Mat Kl(left.K), Dl(left.dist), Kr(right.K), Dr(right.dist), R, T, E, F;
  out.rms_px =
      cv::stereoCalibrate(object, image_l, image_r, Kl, Dl, Kr, Dr,
                          cv::Size(left.width, left.height), R, T, E, F, cv::CALIB_FIX_INTRINSIC);
  out.R = cv::Matx33d(R);
  out.T = cv::Vec3d(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  return out;
}

}  // namespace chaserig::calibration
