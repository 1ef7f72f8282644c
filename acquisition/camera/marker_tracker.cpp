// The predicted-window search and its fall-back to the whole frame.
#include "acquisition/camera/marker_tracker.hpp"

#include <cmath>

namespace chaserig::acquisition::camera {
namespace {
constexpr double kFirstSightingTolerance = 3.0;
}

MarkerTracker::MarkerTracker(std::unique_ptr<MarkerDetector> detector, bool use_window,
                             std::optional<double> expected_size_px)
    : detector_(std::move(detector)),
      use_window_(use_window),
      expected_size_px_(expected_size_px) {}

std::optional<MarkerHit> MarkerTracker::track(const cv::Mat& frame, double time_s) {
  ++stats_.frames;
  const cv::Rect whole(0, 0, frame.cols, frame.rows);
  std::optional<MarkerHit> hit;
  if (use_window_ && last_) {
    // Constant velocity from the last two hits; the window covers the marker, a margin, and
    // the step the prediction may be off by (as large as the last step itself).
    cv::Point2d predicted = last_->px;
    double step = 0.0;
    if (before_ && last_->time_s > before_->time_s) {
      const cv::Point2d v = (last_->px - before_->px) / (last_->time_s - before_->time_s);
      const cv::Point2d d = v * (time_s - last_->time_s);
      predicted += d;
      step = std::hypot(d.x, d.y);
    }
    const double half = std::max(24.0, 2.0 * last_->size_px) + step;
    const cv::Rect window(static_cast<int>(std::floor(predicted.x - half)),
                          static_cast<int>(std::floor(predicted.y - half)),
                          static_cast<int>(std::ceil(2 * half)) + 1,
                          static_cast<int>(std::ceil(2 * half)) + 1);
    hit = detector_->find(frame, window & whole, {predicted, last_->size_px});
    if (hit) ++stats_.window_hits;
  }
  if (!hit) {
    ++stats_.full_frame_searches;
    // Lost: a blob of the marker's size anywhere, the nearest to where it was last seen.
    // Before the first sighting the expected size is only a guess (the user's marker_mm at the
    // plane's distance): it ranks candidates and rules out only the far-off ones.
    SearchHint hint{std::nullopt, expected_size_px_, kFirstSightingTolerance};
    if (last_known_) hint = {last_known_->px, last_known_->size_px};
    hit = detector_->find(frame, whole, hint);
  }
  if (!hit) {
    last_.reset();
    before_.reset();
    return std::nullopt;
  }
  ++stats_.found;
  before_ = last_;
  last_ = Seen{hit->centre_px, time_s, hit->size_px};
  last_known_ = last_;
  return hit;
}

}  // namespace chaserig::acquisition::camera
