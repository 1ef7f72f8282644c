// The `camera:` device: a fingertip marker tracked in the frames of a V4L2 camera or a video
// file, placed on a plane before the screen, with the frames kept under sourcedata/ so `replay:`
// and `chaserig retrack` run the same tracker on them. camera_scheme() is the driver's one
// public entry point; CameraSource is the seam tests use to put a transport underneath.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "acquisition/camera/camera_options.hpp"
#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/camera/plane_projector.hpp"
#include "acquisition/camera/raw_video.hpp"
#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

// camera:N, camera:/dev/videoN or camera:VIDEO_FILE, with detector=blob|apriltag, camera=
// CAMERA_JSON, plane_mm, the detectors' options and the camera's (width, height, fps, ...).
DeviceScheme camera_scheme();

namespace camera {

struct CameraConfig {
  std::string uri;
  TrackerConfig tracker;
  std::string camera_file;     // where the camera model came from (a raw capture's sidecar too)
  nlohmann::json camera_json;  // CAMERA_JSON as read, kept in the raw sidecar
  calibration::CameraModel camera;
  double plane_m = 0.02;
  // The URI's options as given, merged over a re-tracked capture's: kept in the raw sidecar.
  std::map<std::string, std::string> given;
};

class CameraSource final : public Source {
 public:
  // `copy_of`: a video file whose copy is the raw capture (else live frames are encoded).
  CameraSource(std::unique_ptr<FrameTransport> transport, CameraConfig config,
               const SourceContext& ctx, std::optional<RecordedStimulus> stimulus,
               std::optional<std::filesystem::path> copy_of, bool keep_raw);
  ~CameraSource() override;

  const SourceInfo& info() const override { return info_; }
  // Throws InputError when the frames' size is not the camera file's, std::invalid_argument when
  // the run has no calibration to place the marker with.
  void start(TimeNs origin_ns) override;
  ReadStatus read(Sample& out, TimeNs timeout_ns) override;
  void stop() override;
  std::string error() const override { return error_; }
  DeviceReturn await_return(TimeNs timeout_ns) override {
    return transport_->await_return(timeout_ns);
  }
  nlohmann::json session_facts() const override;
  const RecordedStimulus* recorded_stimulus() const override {
    return stimulus_ ? &*stimulus_ : nullptr;
  }
  TrackerStats tracker_stats() const { return tracker_ ? tracker_->stats() : TrackerStats{}; }

 private:
  void open_raw();

  std::unique_ptr<FrameTransport> transport_;
  CameraConfig config_;
  Clock* clock_;
  std::optional<SessionOutput> output_;
  std::optional<RecordedStimulus> stimulus_;
  std::optional<std::filesystem::path> copy_of_;
  bool keep_raw_;
  std::optional<FrameMapping> to_screen_;  // the run's calibration
  // Made at the first start, once the frames are known to be the camera model's.
  std::optional<PlaneProjector> projector_;
  std::optional<MarkerTracker> tracker_;
  SourceInfo info_;
  std::unique_ptr<RawVideoWriter> raw_;
  std::optional<TimeNs> start_ns_;
  bool open_ = false;
  Frame frame_;
  // Live: from a frame's arrival to its sample (tracking, projection), ms; the session's facts.
  std::vector<double> grab_to_sample_ms_;
  std::string error_;
};

}  // namespace camera
}  // namespace chaserig::acquisition
