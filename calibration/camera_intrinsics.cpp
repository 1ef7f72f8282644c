// Builds object/image point lists per view, calibrates, drops outlier views and recalibrates.
#include "calibration/camera_intrinsics.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <string>

#include "calibration/intrinsics_plausibility.hpp"
#include "calibration/view_coverage.hpp"
#include "fitting/core/statistics.hpp"

namespace chaserig::calibration {
namespace {

struct View {
  int index;
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
};

double view_rms(const View& view, const CameraModel& camera, const cv::Mat& rvec,
                const cv::Mat& tvec) {
  std::vector<cv::Point2f> projected;
  cv::projectPoints(view.object, rvec, tvec, camera.K, camera.dist, projected);
  double sum_sq = 0.0;
  for (size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f d = projected[i] - view.image[i];
    sum_sq += d.dot(d);
  }
  return std::sqrt(sum_sq / static_cast<double>(projected.size()));
}

}  // namespace

IntrinsicsResult calibrate_intrinsics(const PatternLayout& board,
                                      const std::vector<std::vector<TagDetection>>& views,
                                      cv::Size image_size, const IntrinsicsOptions& options) {
  IntrinsicsResult out;
  std::vector<View> usable;
  for (size_t i = 0; i < views.size(); ++i) {
    View view{static_cast<int>(i), {}, {}};
    int tags = 0;
    for (const auto& det : views[i]) {
      const TagPlacement* tag = board.find(det.id);
      if (tag == nullptr) continue;
      ++tags;
      for (size_t k = 0; k < 4; ++k) {
        view.object.emplace_back(static_cast<float>(tag->corners_m[k][0]),
                                 static_cast<float>(tag->corners_m[k][1]), 0.0f);
        view.image.emplace_back(static_cast<float>(det.corners_px[k].x),
                                static_cast<float>(det.corners_px[k].y));
      }
    }
    if (tags >= options.min_tags_per_view) {
      usable.push_back(std::move(view));
    } else {
      out.skipped_views.push_back(static_cast<int>(i));
    }
  }

  while (true) {
    if (static_cast<int>(usable.size()) < options.min_views) {
      throw std::runtime_error("camera calibration: " + std::to_string(usable.size()) +
                               " usable views of " + std::to_string(views.size()) +
                               " (a view needs " + std::to_string(options.min_tags_per_view) +
                               " board tags), need at least " + std::to_string(options.min_views));
    }
    std::vector<std::vector<cv::Point3f>> object;
    std::vector<std::vector<cv::Point2f>> image;
    for (const auto& v : usable) {
      object.push_back(v.object);
      image.push_back(v.image);
    }
    cv::Mat K, dist, std_intrinsics, std_extrinsics, view_errors;
    std::vector<cv::Mat> rvecs, tvecs;
    // The overload with standard deviations (Python's calibrateCameraExtended).
    cv::calibrateCamera(object, image, image_size, K, dist, rvecs, tvecs, std_intrinsics,
                        std_extrinsics, view_errors, options.fix_k3 ? cv::CALIB_FIX_K3 : 0);
    out.camera.width = image_size.width;
    out.camera.height = image_size.height;
    out.camera.K = cv::Matx33d(K);
    for (int i = 0; i < 5; ++i) out.camera.dist[i] = dist.at<double>(i);

    out.view_index.clear();
    out.view_rms_px.clear();
    double sum_sq = 0.0;
    size_t points = 0;
    for (size_t i = 0; i < usable.size(); ++i) {
      const double rms = view_rms(usable[i], out.camera, rvecs[i], tvecs[i]);
      out.view_index.push_back(usable[i].index);
      out.view_rms_px.push_back(rms);
      sum_sq += rms * rms * static_cast<double>(usable[i].image.size());
      points += usable[i].image.size();
    }
    out.camera.rms_px = std::sqrt(sum_sq / static_cast<double>(points));

    const double limit = std::max(options.max_view_rms_px, 3.0 * median(out.view_rms_px));
    const auto worst = std::max_element(out.view_rms_px.begin(), out.view_rms_px.end());
    if (*worst <= limit) {
      // OpenCV's order starts fx, fy, cx, cy, k1, k2, p1, p2, k3 (then coefficients not fitted).
      for (size_t i = 0; i < out.report.std_dev.size(); ++i) {
        out.report.std_dev[i] = std_intrinsics.at<double>(static_cast<int>(i));
      }
      out.report.k3_fixed = options.fix_k3;
      out.report.coverage = view_coverage(image, image_size);
      out.report.warnings = implausible_intrinsics(out.camera, out.report.std_dev);
      if (!out.report.coverage.sparse.empty()) {
        out.report.warnings.push_back(out.report.coverage.advice());
      }
      return out;
    }
    // Drop the worst view only: one bad view inflates every other view's error.
    const auto at = static_cast<size_t>(worst - out.view_rms_px.begin());
    out.dropped_views.push_back(usable[at].index);
    usable.erase(usable.begin() + static_cast<long>(at));
  }
}

}  // namespace chaserig::calibration
