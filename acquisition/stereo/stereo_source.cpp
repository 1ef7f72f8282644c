// The stereo: source (two frame streams -> raw captures -> trackers -> pairing by time ->
// triangulation -> samples) and its scheme.
#include "acquisition/stereo/stereo_source.hpp"

#include <cmath>
#include <cstring>
#include <iostream>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/recorded_stimulus.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition {
namespace stereo {
namespace {

// Frames further apart than this fraction of a period are not one moment seen twice.
constexpr double kPairTolerancePeriods = 0.5;
// This many frames in a row without a partner: the two clocks (or rates) disagree.
constexpr std::uint64_t kMaxUnpairedInARow = 30;
const char* const kNames[2] = {"left", "right"};

}  // namespace

StereoSource::StereoSource(std::unique_ptr<camera::FrameTransport> left,
                           std::unique_ptr<camera::FrameTransport> right, StereoRig rig,
                           nlohmann::json rig_json, camera::TrackerConfig tracker, std::string uri,
                           const SourceContext& ctx, StereoFiles files)
    : rig_(std::move(rig)),
      rig_json_(std::move(rig_json)),
      uri_(std::move(uri)),
      clock_(ctx.clock),
      output_(ctx.output),
      keep_raw_(files.keep_raw),
      stimulus_(std::move(files.stimulus)) {
  if (!clock_) throw std::invalid_argument("stereo: needs a rig clock");
  // The expected marker size at 0.6 m, the working distance the rigs use.
  const auto expected = [&](const calibration::CameraModel& m) -> std::optional<double> {
    if (!tracker.marker_m) return std::nullopt;
    return *tracker.marker_m * m.K(0, 0) / 0.6;
  };
  sides_.push_back(Side{std::move(left), camera::make_tracker(tracker, expected(rig_.left)),
                        &rig_.left, std::nullopt, nullptr, files.copies[0]});
  sides_.push_back(Side{std::move(right), camera::make_tracker(tracker, expected(rig_.right)),
                        &rig_.right, std::nullopt, nullptr, files.copies[1]});
  info_.uri = uri_;
  info_.scheme = "stereo";
  info_.tracking_system = "stereo";
  info_.manufacturer = "ChaseRig";
  info_.model = "stereo camera fingertip tracker (" + tracker.detector + " marker, " +
                sides_[0].transport->name() + " + " + sides_[1].transport->name() + ")";
  info_.live = sides_[0].transport->live();
  info_.channels.arrival_time = info_.live;
  info_.channels.quality = true;
  info_.channels.quality_units = "px";
  info_.channels.quality_description =
      "reprojection error of the triangulated fingertip, RMS over both cameras";
  info_.position_frame = PositionFrame::Capture;
}

StereoSource::~StereoSource() {
  try {
    stop();
  } catch (...) {
    // stop() reports a failure to finish the raw captures when called explicitly.
  }
}

void StereoSource::start(TimeNs origin_ns) {
  if (!start_ns_) start_ns_ = origin_ns;
  for (int i = 0; i < 2; ++i) {
    Side& s = sides_[i];
    s.transport->open(*start_ns_);
    const cv::Size size = s.transport->size();
    if (size.width != s.model->width || size.height != s.model->height) {
      throw InputError(uri_ + ": the " + kNames[i] + " camera's frames are " +
                       std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " but the stereo calibration has it at " + std::to_string(s.model->width) +
                       "x" + std::to_string(s.model->height));
    }
    if (!s.raw && keep_raw_ && output_ && output_->keep_raw) {
      const SessionPaths paths = output_->paths("stereo");
      const std::string ext = s.copy_of ? s.copy_of->extension().string() : std::string(".avi");
      nlohmann::json sidecar = {{"URI", uri_},
                                {"Camera", i == 0 ? rig_.left_json : rig_.right_json},
                                {"Stereo", rig_json_},
                                {"FrameTimes", camera::to_string(s.transport->stamp())}};
      s.raw = std::make_unique<camera::RawVideoWriter>(
          paths.raw_capture(std::string(kNames[i]) + ext), std::move(sidecar), size,
          s.transport->nominal_fps(), s.copy_of);
    }
  }
  open_ = true;
}

void StereoSource::stop() {
  if (!open_) return;
  open_ = false;
  for (auto& s : sides_) {
    s.transport->close();
    if (s.raw) s.raw->close({{"FramesWritten", s.transport->stats().frames}});
  }
}

nlohmann::json StereoSource::session_facts() const {
  nlohmann::json facts = {{"URI", uri_},
                          {"Pairs", pairs_},
                          {"UnpairedFrames", unpaired_},
                          {"StereoRms_px", rig_.rms_px},
                          {"Baseline_m", cv::norm(rig_.T)}};
  for (int i = 0; i < 2; ++i) {
    const auto t = sides_[i].transport->stats();
    facts[kNames[i]] = {{"Camera", sides_[i].transport->name()},
                        {"FrameTimes", camera::to_string(sides_[i].transport->stamp())},
                        {"Frames", t.frames},
                        {"FramesDroppedByCamera", t.camera_dropped},
                        {"FramesDroppedByQueue", t.queue_dropped},
                        {"FramesWithMarker", sides_[i].tracker.stats().found}};
  }
  return facts;
}

void StereoSource::keep_raw(Side& side, const camera::Frame& frame, const char* name) {
  if (!side.raw) return;
  try {
    side.raw->write(frame, frame.time_ns - *start_ns_);
  } catch (const std::exception& e) {
    std::cerr << "chaserig: warning: raw video (" << name << ") stopped: " << e.what() << "\n";
    side.raw.reset();
  }
}

ReadStatus StereoSource::fill(Side& side, TimeNs timeout_ns) {
  if (side.pending) return ReadStatus::Ok;
  camera::Frame f;
  const ReadStatus st = side.transport->read(f, timeout_ns);
  if (st == ReadStatus::Ok) {
    keep_raw(side, f, &side == &sides_[0] ? kNames[0] : kNames[1]);
    side.pending = std::move(f);
  } else if (st == ReadStatus::Error) {
    error_ = side.transport->error();
  }
  return st;
}

ReadStatus StereoSource::read(Sample& out, TimeNs timeout_ns) {
  if (!open_ || !start_ns_) {
    error_ = "stereo: read before start";
    return ReadStatus::Error;
  }
  const TimeNs deadline = clock_->now() + timeout_ns;
  for (;;) {
    for (auto& s : sides_) {
      const ReadStatus st = fill(s, std::max<TimeNs>(deadline - clock_->now(), 0));
      if (st != ReadStatus::Ok) return st;
    }
    camera::Frame& l = *sides_[0].pending;
    camera::Frame& r = *sides_[1].pending;
    const double fps = std::max(sides_[0].transport->nominal_fps(), 1.0);
    const double offset_s = seconds_from_ns(l.time_ns - r.time_ns);
    if (std::abs(offset_s) > kPairTolerancePeriods / fps) {
      // The earlier frame has no partner: drop it and wait for the other camera's next.
      ++unpaired_;
      last_offset_ms_ = offset_s * 1e3;
      if (++consecutive_unpaired_ >= kMaxUnpairedInARow) {
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "%s: the two cameras' frame times disagree (by %.1f ms at the last of %llu "
                      "frames in a row without a partner): not one clock, or not one rate",
                      uri_.c_str(), last_offset_ms_,
                      static_cast<unsigned long long>(consecutive_unpaired_));
        error_ = msg;
        return ReadStatus::Error;
      }
      sides_[offset_s < 0 ? 0 : 1].pending.reset();
      continue;
    }
    consecutive_unpaired_ = 0;
    ++pairs_;
    out = Sample{};
    out.host_time_ns = l.time_ns;
    out.sequence = l.number;
    if (info_.live) out.arrival_time_ns = std::max(l.grab_ns, r.grab_ns);
    const double t_s = seconds_from_ns(l.time_ns - *start_ns_);
    const auto hl = sides_[0].tracker.track(l.image, t_s);
    const auto hr = sides_[1].tracker.track(r.image, t_s);
    if (hl && hr) {
      if (const auto p = triangulate(rig_, hl->centre_px, hr->centre_px)) {
        out.position_m = p->point_m;
        out.quality = p->reprojection_px;
        out.valid = true;
      }
    }
    sides_[0].pending.reset();
    sides_[1].pending.reset();
    return ReadStatus::Ok;
  }
}

}  // namespace stereo

namespace {

std::vector<DeviceOption> stereo_options() {
  std::vector<DeviceOption> o = {
      text_option("left", std::nullopt, "the first camera: N (/dev/videoN) or a video file"),
      text_option("right", std::nullopt, "the second camera: N or a video file"),
      text_option("stereo", std::nullopt, "STEREO_JSON from chaserig calibrate stereo (required)"),
  };
  for (auto& d : camera::tracker_options()) o.push_back(std::move(d));
  for (auto& d : camera::capture_options()) o.push_back(std::move(d));
  return o;
}

std::unique_ptr<camera::FrameTransport> transport_of(const std::string& which, const DeviceUri& uri,
                                                     const DeviceOptions& o, Clock& clock,
                                                     std::optional<std::filesystem::path>& copy) {
  const auto given = o.given_text(which);
  if (!given) throw std::invalid_argument(uri.text() + ": give " + which + "=N or a video file");
  if (const auto index = camera::device_index(*given)) {
    return camera::v4l2_transport(*index, camera::capture_settings(o, uri.text()), clock);
  }
  copy = *given;
  std::optional<camera::FrameTable> table;
  if (camera::raw_sidecar(*given)) table = camera::read_raw_video(*given).table;
  return camera::video_file_transport(*given, clock, std::move(table));
}

}  // namespace

DeviceScheme stereo_scheme() {
  DeviceScheme s;
  s.scheme = "stereo";
  s.summary =
      "the fingertip marker seen by two calibrated cameras (V4L2 or video files), paired by "
      "frame time and triangulated in 3-D; both videos kept under sourcedata/";
  s.example = "stereo:?left=0&right=2&stereo=stereo.json";
  s.options = stereo_options();
  s.open = [](const DeviceUri& uri, const DeviceOptions& o,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("stereo: needs a rig clock");
    const auto file = o.given_text("stereo");
    if (!file) {
      throw std::invalid_argument(uri.text() +
                                  ": give stereo=STEREO_JSON (from chaserig calibrate stereo)");
    }
    const nlohmann::json rig_json = read_json_file(*file);
    stereo::StereoRig rig = stereo::stereo_from_json(rig_json, *file);
    stereo::StereoFiles files;
    auto left = transport_of("left", uri, o, *ctx.clock, files.copies[0]);
    auto right = transport_of("right", uri, o, *ctx.clock, files.copies[1]);
    if (left->live() != right->live()) {
      throw std::invalid_argument(uri.text() +
                                  ": give two cameras or two video files, not one of each");
    }
    return std::make_unique<stereo::StereoSource>(std::move(left), std::move(right), std::move(rig),
                                                  rig_json, camera::tracker_config(uri, o),
                                                  uri.text(), ctx, std::move(files));
  };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions& o) {
    const auto left = o.given_text("left");
    return left && camera::device_index(*left).has_value();
  };
  s.reads_raw = [](const std::filesystem::path& p) {
    const auto sidecar = camera::raw_sidecar(p);
    return sidecar && sidecar->contains("Stereo");
  };
  s.open_raw = [](const std::filesystem::path& p, const DeviceOptions&,
                  const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    // Either half names the pair: ..._raw.left.EXT and ..._raw.right.EXT.
    std::array<std::filesystem::path, 2> halves;
    const std::string name = p.filename().string();
    for (int i = 0; i < 2; ++i) {
      std::string other = name;
      for (const char* side : {".left.", ".right."}) {
        if (const auto at = other.rfind(side); at != std::string::npos) {
          other.replace(at, std::strlen(side), i == 0 ? ".left." : ".right.");
          break;
        }
      }
      halves[i] = p.parent_path() / other;
      if (!camera::raw_sidecar(halves[i])) {
        throw InputError(p.string() + ": the other half of the stereo pair (" + other +
                         ") is missing");
      }
    }
    const auto left = camera::read_raw_video(halves[0]);
    const auto right = camera::read_raw_video(halves[1]);
    const std::string where = camera::sidecar_of(halves[0]).string();
    const nlohmann::json rig_json = left.sidecar["Stereo"];
    const DeviceUri recorded = DeviceUri::parse(chaserig::json::string(
        chaserig::json::member(left.sidecar, "URI", where), where + ": URI"));
    const DeviceOptions options(recorded, stereo_options());
    stereo::StereoFiles files;
    files.keep_raw = false;
    if (const auto session = session_of_raw_capture(halves[0])) {
      files.stimulus = recorded_stimulus_of(*session);
    }
    return std::make_unique<stereo::StereoSource>(
        camera::video_file_transport(halves[0].string(), *ctx.clock, left.table),
        camera::video_file_transport(halves[1].string(), *ctx.clock, right.table),
        stereo::stereo_from_json(rig_json, where + ": Stereo"), rig_json,
        camera::tracker_config(recorded, options), "replay:" + p.string(), ctx, std::move(files));
  };
  return s;
}

}  // namespace chaserig::acquisition
