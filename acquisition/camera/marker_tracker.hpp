// Follows the marker from frame to frame: the detector searches a window around the position
// predicted from the last two hits, and the whole frame when the marker is not in it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "acquisition/camera/marker_detector.hpp"

namespace chaserig::acquisition::camera {

struct TrackerStats {
  std::uint64_t frames = 0;
  std::uint64_t found = 0;
  std::uint64_t window_hits = 0;  // found inside the predicted window
  std::uint64_t full_frame_searches = 0;
};

class MarkerTracker {
 public:
  // `use_window` false searches every frame whole (for benchmarks and comparisons).
  // `expected_size_px`, when known (the marker's size at the working distance), ranks what may
  // start the track and rules out blobs over 3 times off it; once tracking, the marker's own
  // last size gates (within 2 times).
  explicit MarkerTracker(std::unique_ptr<MarkerDetector> detector, bool use_window = true,
                         std::optional<double> expected_size_px = std::nullopt);

  // The marker in this frame (taken at `time_s`), or nullopt when it is not seen: never a guess.
  std::optional<MarkerHit> track(const cv::Mat& frame, double time_s);
  const TrackerStats& stats() const { return stats_; }
  MarkerDetector& detector() { return *detector_; }

 private:
  struct Seen {
    cv::Point2d px;
    double time_s;
    double size_px;
  };
  std::unique_ptr<MarkerDetector> detector_;
  bool use_window_;
  std::optional<double> expected_size_px_;
  std::optional<Seen> last_, before_;  // the last two hits, if the marker was seen last frame
  std::optional<Seen> last_known_;     // where it was last seen, however long ago
  TrackerStats stats_;
};

}  // namespace chaserig::acquisition::camera
