// What a camera URI declares and how it becomes a tracker and capture settings, shared by the
// one-camera `camera:` and the two-camera `stereo:` drivers: detector, marker, search window,
// blob and tag options; width, height, fps, exposure, pixel format; camera:N or a file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/camera/blob_detector.hpp"
#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/camera/marker_tracker.hpp"
#include "acquisition/camera/tag_marker_detector.hpp"
#include "acquisition/device_options.hpp"
#include "acquisition/device_uri.hpp"

namespace chaserig::acquisition::camera {

struct TrackerConfig {
  std::string detector = "blob";
  BlobOptions blob;
  TagMarkerOptions tag;
  std::optional<double> marker_m;  // the marker's diameter (blob) or side (tag), for its size
  bool window = true;              // search a predicted window first
};

std::vector<DeviceOption> tracker_options();
std::vector<DeviceOption> capture_options();
TrackerConfig tracker_config(const DeviceUri& uri, const DeviceOptions& options);
CameraSettings capture_settings(const DeviceOptions& options, const std::string& uri);
// `expected_size_px`: the marker's size at the working distance, when known.
MarkerTracker make_tracker(const TrackerConfig& config, std::optional<double> expected_size_px);

// The camera index of `N` or `/dev/videoN`, or nullopt for a file path.
std::optional<int> device_index(const std::string& text);
// A value as a URI carries it: unreserved characters as they are, the rest percent-encoded.
std::string uri_encoded(const std::string& text);

}  // namespace chaserig::acquisition::camera
