// The blob detector: threshold, components, gates, coverage-weighted centroid.
#include "acquisition/camera/blob_detector.hpp"

#include <charconv>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace chaserig::acquisition::camera {

BlobDetector::BlobDetector(BlobOptions options) : options_(std::move(options)) {}

void BlobDetector::make_mask(const cv::Mat& roi) {
  if (!options_.hue_deg) {
    if (roi.channels() == 1) {
      roi.copyTo(grey_);
    } else {
      cv::cvtColor(roi, grey_, cv::COLOR_BGR2GRAY);
    }
    cv::compare(grey_, options_.threshold, mask_, cv::CMP_GE);
    return;
  }
  if (roi.channels() != 3) throw std::invalid_argument("a colour marker needs a colour camera");
  cv::cvtColor(roi, hsv_, cv::COLOR_BGR2HSV);
  // 8-bit HSV keeps hue in 0-180 (degrees / 2).
  const double lo = options_.hue_deg->first / 2.0, hi = options_.hue_deg->second / 2.0;
  const cv::Scalar floor_sv(0, options_.min_saturation, options_.min_value);
  if (lo <= hi) {
    cv::inRange(hsv_, cv::Scalar(lo, floor_sv[1], floor_sv[2]), cv::Scalar(hi, 255, 255), mask_);
  } else {
    cv::Mat upper;
    cv::inRange(hsv_, cv::Scalar(lo, floor_sv[1], floor_sv[2]), cv::Scalar(180, 255, 255), mask_);
    cv::inRange(hsv_, cv::Scalar(0, floor_sv[1], floor_sv[2]), cv::Scalar(hi, 255, 255), upper);
    mask_ |= upper;
  }
}

std::optional<MarkerHit> BlobDetector::find(const cv::Mat& frame, const cv::Rect& region,
                                            const SearchHint& hint) {
  const cv::Rect r = region & cv::Rect(0, 0, frame.cols, frame.rows);
  if (r.area() == 0) return std::nullopt;
  const cv::Mat roi = frame(r);
  make_mask(roi);
  const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
  int best = -1;
  double best_score = 0.0;
  for (int i = 1; i < n; ++i) {
    const int w = stats_.at<int>(i, cv::CC_STAT_WIDTH), h = stats_.at<int>(i, cv::CC_STAT_HEIGHT);
    const double area = stats_.at<int>(i, cv::CC_STAT_AREA);
    const double diameter = std::sqrt(4.0 * area / CV_PI);
    if (diameter < options_.min_diameter_px || diameter > options_.max_diameter_px) continue;
    if (area < options_.min_fill * w * h) continue;
    if (std::max(w, h) > options_.max_aspect * std::min(w, h)) continue;
    const cv::Point2d c(r.x + centroids_.at<double>(i, 0), r.y + centroids_.at<double>(i, 1));
    const auto score = candidate_score(hint, c, diameter);
    if (score && (best < 0 || *score > best_score)) {
      best = i;
      best_score = *score;
    }
  }
  if (best < 0) return std::nullopt;

  const int bx = stats_.at<int>(best, cv::CC_STAT_LEFT), by = stats_.at<int>(best, cv::CC_STAT_TOP);
  const int bw = stats_.at<int>(best, cv::CC_STAT_WIDTH),
            bh = stats_.at<int>(best, cv::CC_STAT_HEIGHT);
  const double area = stats_.at<int>(best, cv::CC_STAT_AREA);
  MarkerHit hit;
  hit.size_px = std::sqrt(4.0 * area / CV_PI);
  if (options_.hue_deg) {
    hit.centre_px = {r.x + centroids_.at<double>(best, 0), r.y + centroids_.at<double>(best, 1)};
    return hit;
  }
  // Brightness: each pixel weighs by how much of it the marker covers, estimated from its grey
  // level between the background around the blob and the blob's inside, so the anti-aliased
  // edge counts in proportion and the centroid is sub-pixel. Pixels of other blobs are left out.
  const cv::Rect box = cv::Rect(bx - 2, by - 2, bw + 4, bh + 4) & cv::Rect(0, 0, r.width, r.height);
  double ring = 0.0, ring_n = 0.0, inside = 0.0, inside_n = 0.0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const auto* g = grey_.ptr<std::uint8_t>(y);
    const auto* l = labels_.ptr<int>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      const bool edge =
          y == box.y || x == box.x || y == box.y + box.height - 1 || x == box.x + box.width - 1;
      if (edge && l[x] == 0) {
        ring += g[x];
        ++ring_n;
      } else if (l[x] == best) {
        inside += g[x];
        ++inside_n;
      }
    }
  }
  const double bg = ring_n > 0 ? ring / ring_n : 0.0;
  const double fg = inside_n > 0 ? inside / inside_n : 255.0;
  const double span = std::max(fg - bg, 1.0);
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const auto* g = grey_.ptr<std::uint8_t>(y);
    const auto* l = labels_.ptr<int>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      if (l[x] != 0 && l[x] != best) continue;
      const double w = std::clamp((g[x] - bg) / span, 0.0, 1.0);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  if (sw <= 0.0) return std::nullopt;
  hit.centre_px = {r.x + sx / sw, r.y + sy / sw};
  return hit;
}

std::pair<double, double> parse_hue_range(const std::string& text, const std::string& where) {
  const auto dash = text.find('-');
  double lo = 0, hi = 0;
  auto number = [](const std::string& s, double& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size() && v >= 0 && v <= 360;
  };
  if (dash == std::string::npos || !number(text.substr(0, dash), lo) ||
      !number(text.substr(dash + 1), hi)) {
    throw std::invalid_argument(where +
                                ": hue must be H1-H2 in degrees, 0 to 360 (e.g. 100-140, "
                                "or 340-20 for red), not '" +
                                text + "'");
  }
  return {lo, hi};
}

}  // namespace chaserig::acquisition::camera
