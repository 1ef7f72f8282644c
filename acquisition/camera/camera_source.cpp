// The camera: source (frames -> raw capture -> marker tracker -> plane -> samples) and its
// scheme: URI forms, declared options, discovery, and replay of raw captures.
#include "acquisition/camera/camera_source.hpp"

#include <iostream>

#include "acquisition/camera/camera_devices.hpp"
#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/recorded_stimulus.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/statistics.hpp"

namespace chaserig::acquisition {
namespace camera {
namespace {

FrameMapping need_calibration(const std::optional<FrameMapping>& to_screen,
                              const std::string& uri) {
  if (!to_screen) {
    throw std::invalid_argument(
        uri +
        ": a camera places the fingertip on a plane before the screen, so it needs the "
        "run's --calibration CALIB_JSON (chaserig calibrate screen, with this camera)");
  }
  return *to_screen;
}

}  // namespace

CameraSource::CameraSource(std::unique_ptr<FrameTransport> transport, CameraConfig config,
                           const SourceContext& ctx, std::optional<RecordedStimulus> stimulus,
                           std::optional<std::filesystem::path> copy_of, bool keep_raw)
    : transport_(std::move(transport)),
      config_(std::move(config)),
      clock_(ctx.clock),
      output_(ctx.output),
      stimulus_(std::move(stimulus)),
      copy_of_(std::move(copy_of)),
      keep_raw_(keep_raw),
      to_screen_(ctx.to_screen) {
  if (!clock_) throw std::invalid_argument("camera: needs a rig clock");
  info_.uri = config_.uri;
  info_.scheme = "camera";
  info_.tracking_system = "camera";
  info_.manufacturer = "ChaseRig";
  info_.model = "camera fingertip tracker (" + config_.tracker.detector + " marker, " +
                transport_->name() + ")";
  info_.live = transport_->live();
  info_.channels.arrival_time = info_.live;
  // A tag gives its orientation too (a blob has none).
  info_.channels.orientation = config_.tracker.detector == "apriltag";
  info_.position_frame = PositionFrame::Capture;
}

CameraSource::~CameraSource() {
  try {
    stop();
  } catch (...) {
    // stop() reports a failure to finish the raw capture when called explicitly.
  }
}

void CameraSource::start(TimeNs origin_ns) {
  if (!start_ns_) start_ns_ = origin_ns;
  transport_->open(*start_ns_);
  open_ = true;
  const cv::Size size = transport_->size();
  const auto& cam = config_.camera;
  if (size.width != cam.width || size.height != cam.height) {
    throw InputError(config_.uri + ": the frames are " + std::to_string(size.width) + "x" +
                     std::to_string(size.height) + " but " + config_.camera_file +
                     " was calibrated at " + std::to_string(cam.width) + "x" +
                     std::to_string(cam.height) +
                     " (calibrate the camera at this size, or set width= and height=)");
  }
  if (!projector_) {
    projector_.emplace(config_.camera, need_calibration(to_screen_, config_.uri), config_.plane_m);
    const auto& marker = config_.tracker.marker_m;
    tracker_.emplace(make_tracker(
        config_.tracker, marker ? std::optional(projector_->pixels_for(*marker)) : std::nullopt));
  }
  if (!raw_) open_raw();
}

void CameraSource::open_raw() {
  if (!keep_raw_ || !output_ || !output_->keep_raw) return;
  const SessionPaths paths = output_->paths(to_bids_label(info_.tracking_system));
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [k, v] : config_.given) options[k] = v;
  nlohmann::json sidecar = {{"URI", config_.uri},
                            {"Options", options},
                            {"Camera", config_.camera_json},
                            {"FrameTimes", to_string(transport_->stamp())},
                            {"Size", {transport_->size().width, transport_->size().height}},
                            {"NominalFps", transport_->nominal_fps()}};
  const std::string ext = copy_of_ ? copy_of_->extension().string() : std::string(".avi");
  raw_ = std::make_unique<RawVideoWriter>(paths.raw_capture(ext.empty() ? "video" : ext.substr(1)),
                                          std::move(sidecar), transport_->size(),
                                          transport_->nominal_fps(), copy_of_);
}

nlohmann::json CameraSource::session_facts() const {
  const TransportStats t = transport_->stats();
  const TrackerStats k = tracker_stats();
  nlohmann::json facts = {{"URI", config_.uri},
                          {"Detector", config_.tracker.detector},
                          {"FrameTimes", to_string(transport_->stamp())},
                          {"Frames", t.frames},
                          {"FramesDroppedByCamera", t.camera_dropped},
                          {"FramesDroppedByQueue", t.queue_dropped},
                          {"FramesWithMarker", k.found},
                          {"FullFrameSearches", k.full_frame_searches},
                          {"Camera", config_.camera_file},
                          {"PlaneHeight_m", config_.plane_m}};
  if (raw_) facts["RawVideo"] = raw_->video().filename().string();
  if (!grab_to_sample_ms_.empty()) {
    facts["GrabToSample_ms"] = {{"Median", median(grab_to_sample_ms_)},
                                {"P99", percentile(grab_to_sample_ms_, 99)},
                                {"Max", percentile(grab_to_sample_ms_, 100)}};
  }
  return facts;
}

void CameraSource::stop() {
  if (!open_) return;
  open_ = false;
  transport_->close();
  // A tracker that rarely saw the marker is most often set up wrong: say what to look at.
  const TrackerStats k = tracker_stats();
  if (k.frames >= 30 && k.found * 2 < k.frames) {
    std::cerr << "chaserig: warning: " << config_.uri << ": the marker was seen in only "
              << (100 * k.found / k.frames) << " % of " << k.frames
              << " frames (check threshold= or hue=, marker_mm=, the lighting and the view)\n";
  }
  if (raw_) {
    const TransportStats t = transport_->stats();
    raw_->close({{"FramesWritten", t.frames},
                 {"FramesDroppedByCamera", t.camera_dropped},
                 {"FramesDroppedByQueue", t.queue_dropped}});
  }
}

ReadStatus CameraSource::read(Sample& out, TimeNs timeout_ns) {
  if (!open_ || !start_ns_) {
    error_ = "camera: read before start";
    return ReadStatus::Error;
  }
  const ReadStatus st = transport_->read(frame_, timeout_ns);
  if (st != ReadStatus::Ok) {
    if (st == ReadStatus::Error) error_ = transport_->error();
    return st;
  }
  const TimeNs since_start = frame_.time_ns - *start_ns_;
  out = Sample{};
  out.host_time_ns = frame_.time_ns;
  out.sequence = frame_.number;
  if (info_.live) out.arrival_time_ns = frame_.grab_ns;
  const auto hit = tracker_->track(frame_.image, seconds_from_ns(since_start));
  if (hit) {
    if (const auto p = projector_->camera_point(hit->centre_px)) {
      out.position_m = *p;
      out.valid = true;
      if (info_.channels.orientation) {
        const auto& tag = static_cast<TagMarkerDetector&>(tracker_->detector());
        out.orientation = tag_orientation(tag.last_corners(), config_.camera);
      }
    }
  }
  // Capped at 4.6 h of 60 fps, so a long session's memory stays bounded.
  if (!clock_->is_manual() && grab_to_sample_ms_.size() < 1'000'000) {
    grab_to_sample_ms_.push_back(seconds_from_ns(clock_->now() - frame_.grab_ns) * 1e3);
  }
  // Encoded after the sample is made, so the raw copy never delays it.
  if (raw_) {
    try {
      raw_->write(frame_, since_start);
    } catch (const std::exception& e) {
      // The samples matter more than their raw copy: the session goes on without it.
      std::cerr << "chaserig: warning: raw video stopped: " << e.what() << "\n";
      raw_.reset();
    }
  }
  return ReadStatus::Ok;
}

}  // namespace camera

namespace {

std::vector<DeviceOption> camera_options() {
  std::vector<DeviceOption> o = {
      text_option("camera", std::nullopt, "CAMERA_JSON from chaserig calibrate camera (required)"),
      number_option("plane_mm", 20, -1000, 3000, "mm",
                    "height of the fingertip's plane above the screen (screen z)"),
  };
  for (auto& d : camera::tracker_options()) o.push_back(std::move(d));
  for (auto& d : camera::capture_options()) o.push_back(std::move(d));
  return o;
}

// `recorded`: a raw capture's sidecar, whose camera model serves unless the URI names another.
camera::CameraConfig config_of(const DeviceUri& uri, const DeviceOptions& o,
                               const nlohmann::json* recorded = nullptr) {
  camera::CameraConfig c;
  c.uri = uri.text();
  c.given = uri.options();
  c.tracker = camera::tracker_config(uri, o);
  if (const auto file = o.given_text("camera")) {
    c.camera_file = *file;
    c.camera_json = read_json_file(*file);
  } else if (recorded && recorded->contains("Camera")) {
    c.camera_file = "the raw capture's sidecar";
    c.camera_json = (*recorded)["Camera"];
  } else {
    throw std::invalid_argument(uri.text() +
                                ": give camera=CAMERA_JSON (from chaserig calibrate camera)");
  }
  c.camera = calibration::camera_from_json(c.camera_json, c.camera_file);
  c.plane_m = o.number("plane_mm") * 1e-3;
  return c;
}

// A video file; a raw capture brings its frame table, its session's stimulus and its camera.
std::unique_ptr<Source> open_file(const std::filesystem::path& path, const DeviceUri& uri,
                                  const DeviceOptions& options, const SourceContext& ctx,
                                  bool keep_raw) {
  std::optional<camera::RawVideo> raw;
  std::optional<RecordedStimulus> stimulus;
  if (camera::is_raw_video(path)) {
    raw = camera::read_raw_video(path);
    if (const auto session = session_of_raw_capture(path)) {
      stimulus = recorded_stimulus_of(*session);
    }
  }
  auto config = config_of(uri, options, raw ? &raw->sidecar : nullptr);
  return std::make_unique<camera::CameraSource>(
      camera::video_file_transport(path.string(), *ctx.clock,
                                   raw ? std::optional(raw->table) : std::nullopt),
      std::move(config), ctx, std::move(stimulus), path, keep_raw);
}

// A raw capture's options under the URI's own: what re-tracking it changes. Its camera model is
// the one kept in the sidecar, so the original CAMERA_JSON need not be where it was.
DeviceUri retrack_uri(const std::filesystem::path& video, const DeviceUri& given) {
  const auto raw = camera::read_raw_video(video);
  std::map<std::string, std::string> merged;
  if (const auto it = raw.sidecar.find("Options"); it != raw.sidecar.end() && it->is_object()) {
    for (const auto& [k, v] : it->items()) {
      if (v.is_string() && k != "camera") merged[k] = v.get<std::string>();
    }
  }
  for (const auto& [k, v] : given.options()) merged[k] = v;
  std::string text = "camera:" + camera::uri_encoded(video.string());
  char sep = '?';
  for (const auto& [k, v] : merged) {
    text += sep + k + "=" + camera::uri_encoded(v);
    sep = '&';
  }
  return DeviceUri::parse(text);
}

}  // namespace

DeviceScheme camera_scheme() {
  DeviceScheme s;
  s.scheme = "camera";
  s.summary =
      "a fingertip marker (bright or coloured blob, or AprilTag) tracked by a V4L2 camera or in "
      "a video file, on a plane before the screen; frames kept under sourcedata/";
  s.example = "camera:0?camera=camera.json&detector=blob&plane_mm=20";
  s.options = camera_options();
  s.open = [](const DeviceUri& uri, const DeviceOptions& options,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("camera: needs a rig clock");
    if (uri.path().empty()) {
      throw std::invalid_argument(uri.text() +
                                  ": give camera:N (/dev/videoN) or camera:VIDEO_FILE");
    }
    if (const auto index = camera::device_index(uri.path())) {
      return std::make_unique<camera::CameraSource>(
          camera::v4l2_transport(*index, camera::capture_settings(options, uri.text()), *ctx.clock),
          config_of(uri, options), ctx, std::nullopt, std::nullopt, true);
    }
    if (camera::is_raw_video(uri.path())) {
      const DeviceUri merged = retrack_uri(uri.path(), uri);
      return open_file(uri.path(), merged, DeviceOptions(merged, camera_options()), ctx, true);
    }
    return open_file(uri.path(), uri, options, ctx, true);
  };
  s.discover = [] { return camera::discover_cameras(); };
  // A camera follows the world's time; a video file is re-tracked as fast as it goes.
  s.paced_by_world = [](const DeviceUri& uri, const DeviceOptions&) {
    return camera::device_index(uri.path()).has_value();
  };
  s.reads_raw = [](const std::filesystem::path& p) { return camera::is_raw_video(p); };
  s.reopens_raw = true;
  s.open_raw = [](const std::filesystem::path& p, const DeviceOptions&,
                  const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    const DeviceUri merged = retrack_uri(p, DeviceUri::parse("camera:"));
    return open_file(p, merged, DeviceOptions(merged, camera_options()), ctx, false);
  };
  return s;
}

}  // namespace chaserig::acquisition
