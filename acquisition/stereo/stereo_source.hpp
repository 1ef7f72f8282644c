// The `stereo:` device: the fingertip marker tracked by two cameras (V4L2 or video files) whose
// frames are paired by time and triangulated in full 3-D, each sample's reprojection error kept
// as its quality. stereo_scheme() is the driver's one public entry point; StereoSource is the
// seam tests use to put transports underneath.
#pragma once

#include <memory>

#include "acquisition/camera/camera_options.hpp"
#include "acquisition/camera/raw_video.hpp"
#include "acquisition/device_scheme.hpp"
#include "acquisition/stereo/stereo_rig.hpp"

namespace chaserig::acquisition {

// stereo:?left=N|VIDEO&right=N|VIDEO&stereo=STEREO_JSON, with the camera tracker's options.
DeviceScheme stereo_scheme();

namespace stereo {

// Where a stereo run's frames come from beyond the transports, and what it keeps of them.
struct StereoFiles {
  // Per camera, the video file whose copy is its raw capture (else frames are encoded).
  std::array<std::optional<std::filesystem::path>, 2> copies;
  bool keep_raw = true;                      // false: a replay of a raw capture
  std::optional<RecordedStimulus> stimulus;  // a replayed session's own targets
};

class StereoSource final : public Source {
 public:
  StereoSource(std::unique_ptr<camera::FrameTransport> left,
               std::unique_ptr<camera::FrameTransport> right, StereoRig rig,
               nlohmann::json rig_json, camera::TrackerConfig tracker, std::string uri,
               const SourceContext& ctx, StereoFiles files);
  ~StereoSource() override;

  const SourceInfo& info() const override { return info_; }
  void start(
      TimeNs origin_ns) override;  // throws InputError when a camera's size is not its model's
  ReadStatus read(Sample& out, TimeNs timeout_ns) override;
  void stop() override;
  std::string error() const override { return error_; }
  nlohmann::json session_facts() const override;
  const RecordedStimulus* recorded_stimulus() const override {
    return stimulus_ ? &*stimulus_ : nullptr;
  }

 private:
  struct Side {
    std::unique_ptr<camera::FrameTransport> transport;
    camera::MarkerTracker tracker;
    const calibration::CameraModel* model;
    std::optional<camera::Frame> pending;
    std::unique_ptr<camera::RawVideoWriter> raw;
    std::optional<std::filesystem::path> copy_of;
  };
  ReadStatus fill(Side& side, TimeNs timeout_ns);
  void keep_raw(Side& side, const camera::Frame& frame, const char* name);

  StereoRig rig_;
  nlohmann::json rig_json_;
  std::string uri_;
  Clock* clock_;
  std::optional<SessionOutput> output_;
  bool keep_raw_;
  std::optional<RecordedStimulus> stimulus_;
  std::vector<Side> sides_;  // left, right
  SourceInfo info_;
  std::optional<TimeNs> start_ns_;
  bool open_ = false;
  std::uint64_t pairs_ = 0, unpaired_ = 0, consecutive_unpaired_ = 0;
  double last_offset_ms_ = 0.0;
  std::string error_;
};

}  // namespace stereo
}  // namespace chaserig::acquisition
