// Test helper: a simulated subject recorded at a camera's rate on the marker's plane, and the
// video a known camera takes of its fingertip, with the display, camera and calibration files a
// `camera:` run needs: the ground truth for camera tests and the accuracy benchmark.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "acquisition/dataset/session_reader.hpp"
#include "camera_scene.hpp"

namespace chaserig::camera_test {

struct RenderedSession {
  std::filesystem::path dir, display, camera, calibration, video;
  std::vector<std::array<double, 3>> truth;  // per frame, screen frame, metres
};

// A 0.5 m x 0.3 m display; `seconds` of the subject at 60 Hz (seed), rendered by `scene` with
// the frames for which `hidden` is true showing no marker. Throws on failure.
RenderedSession render_session(const std::filesystem::path& dir, const SceneOptions& scene,
                               std::uint64_t seed, double seconds,
                               const std::function<bool(std::size_t)>& hidden);

struct RenderedStereo {
  std::filesystem::path dir, display, stereo, calibration, left_video, right_video;
  std::vector<std::array<double, 3>> truth;  // per frame, screen frame: full 3-D
};

// The same subject seen by the pair `left`, `right`, the fingertip also moving toward and away
// from the screen (20 +- 30 mm); STEREO_JSON from their true poses, CALIB_JSON the left's.
RenderedStereo render_stereo_session(const std::filesystem::path& dir, const SceneOptions& left,
                                     const SceneOptions& right, std::uint64_t seed, double seconds);

// How far the recorded fingertip is from the rendered one, over the valid samples (frame k
// against truth k): the first `dims` axes (2: in the plane, 3: in full).
struct TrackErrors {
  double rms_m = 0.0, max_m = 0.0;
  std::size_t valid = 0;
};
TrackErrors track_errors(const acquisition::MotionRecording& recorded,
                         const std::vector<std::array<double, 3>>& truth, int dims);

}  // namespace chaserig::camera_test
