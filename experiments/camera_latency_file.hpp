// The latency test's result file: every flash and the summary as JSON, with what the numbers
// depend on (camera, stamp source, display), and where it goes (a folder or a session's).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/camera_latency.hpp"

namespace chaserig::experiments {

struct LatencySetup {
  std::string device;       // as given: camera:N
  std::string camera;       // /dev/videoN
  std::string frame_stamp;  // how frame times were obtained (FrameStamp's text)
  int width_px = 0, height_px = 0;
  double nominal_fps = 0;  // 0: unknown
  std::string flip_stamp;  // how flip times were obtained
  double refresh_hz = 0;   // the display's nominal refresh, 0: unknown
  bool fullscreen = false;
  std::string patch;  // "whole screen" or its size
  LatencyOptions options;
};

nlohmann::json latency_json(const LatencyResult& result, const LatencySetup& setup);

// `DATASET/derivatives/chaserig-latency/sub-ID/ses-ID/sub-ID_ses-ID_camera-latency.json` for a
// session folder DATASET/sub-ID/ses-ID; throws std::invalid_argument when it is not named so.
std::filesystem::path session_latency_path(const std::filesystem::path& session_dir);
// DIR/camera_latency.json.
std::filesystem::path folder_latency_path(const std::filesystem::path& dir);

}  // namespace chaserig::experiments
