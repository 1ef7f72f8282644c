// Replays motion.tsv rows through the Source interface: each row's latency becomes its host time
// relative to the replay's start, so recording a replay reproduces the original samples.
#include "acquisition/replay/replay_source.hpp"

#include <cmath>
#include <stdexcept>

#include "acquisition/dataset/recorded_stimulus.hpp"
#include "acquisition/dataset/session_reader.hpp"

namespace chaserig::acquisition {
namespace {

class ReplaySource final : public Source {
 public:
  ReplaySource(const DeviceUri& uri, const SourceContext& ctx)
      : clock_(ctx.clock), recording_(read_motion(uri.path())) {
    info_.uri = uri.text();
    info_.scheme = "replay";
    info_.tracking_system = recording_.paths.tracksys;
    info_.manufacturer = "ChaseRig";
    info_.model = "replay of " + uri.path();
    if (recording_.sidecar.is_object() && recording_.sidecar.contains("SamplingFrequency") &&
        recording_.sidecar["SamplingFrequency"].is_number()) {
      info_.nominal_rate_hz = recording_.sidecar["SamplingFrequency"].get<double>();
    }
    info_.live = false;
    info_.channels = recording_.extra_channels;
    // A session that does not say is screen-frame, as the dataset contract has it.
    info_.position_frame = recording_.position_frame.value_or(PositionFrame::Screen);
    stimulus_ = recorded_stimulus_of(recording_.paths);
  }

  const SourceInfo& info() const override { return info_; }
  const RecordedStimulus* recorded_stimulus() const override { return &stimulus_; }
  void start(TimeNs origin_ns) override {
    t0_ = origin_ns;
    next_ = 0;
  }
  void stop() override {}

  ReadStatus read(Sample& out, TimeNs timeout_ns) override {
    if (next_ >= recording_.latency_s.size()) return ReadStatus::EndOfStream;
    const TimeNs recorded = ns_from_seconds(recording_.latency_s[next_]);
    const TimeNs t = t0_ + recorded;
    const TimeNs now = clock_->now();
    if (t > now + timeout_ns) {
      clock_->sleep_until(now + timeout_ns);
      return ReadStatus::Timeout;
    }
    clock_->sleep_until(t);
    out = Sample{};
    out.host_time_ns = t;
    out.device_time_ns = recorded;
    out.sequence = next_;
    out.valid = recording_.valid[next_];
    out.position_m = recording_.finger_m[next_];
    fill_extras(out);
    ++next_;
    return ReadStatus::Ok;
  }

 private:
  // The recording's extra columns back into the sample, so they are written again as they were.
  void fill_extras(Sample& out) const {
    const auto& x = recording_.extra;
    auto value = [&](const char* name) -> std::optional<double> {
      const auto it = x.find(name);
      if (it == x.end() || std::isnan(it->second[next_])) return std::nullopt;
      return it->second[next_];
    };
    auto flag = [&](const char* name) -> std::optional<bool> {
      const auto v = value(name);
      return v ? std::optional<bool>(*v != 0.0) : std::nullopt;
    };
    auto time = [&](const char* name) -> std::optional<TimeNs> {
      const auto v = value(name);
      return v ? std::optional<TimeNs>(t0_ + ns_from_seconds(*v)) : std::nullopt;
    };
    if (const auto d = value("device_time")) out.device_time_ns = ns_from_seconds(*d);
    out.arrival_time_ns = time("arrival_time");
    if (const auto w = value("finger_quat_w")) {
      out.orientation = {*w, value("finger_quat_x").value_or(0), value("finger_quat_y").value_or(0),
                         value("finger_quat_z").value_or(0)};
    }
    out.pressure = value("finger_pressure");
    if (const auto tx = value("finger_tilt_x")) {
      out.tilt = {*tx, value("finger_tilt_y").value_or(0)};
    }
    out.tip = flag("finger_tip");
    out.in_range = flag("finger_in_range");
    out.touch = flag("finger_touch");
    out.quality = value("finger_quality");
    if (const auto cx = value("capture_x")) {
      out.capture_position_m = {*cx, value("capture_y").value_or(0),
                                value("capture_z").value_or(0)};
    }
  }

  Clock* clock_;
  SourceInfo info_;
  MotionRecording recording_;
  RecordedStimulus stimulus_;
  TimeNs t0_ = 0;
  std::size_t next_ = 0;
};

}  // namespace

DeviceScheme replay_scheme() {
  DeviceScheme s;
  s.scheme = "replay";
  s.summary = "replays a recorded session's motion.tsv; its events drive the presenter";
  s.example =
      "replay:DATASET/sub-01/ses-01/motion/sub-01_ses-01_task-chase_tracksys-sim_motion.tsv";
  s.options = {choice_option("pace", {"asap", "realtime"},
                             "asap: as fast as possible; realtime: at the recorded pace")};
  s.open = [](const DeviceUri& uri, const DeviceOptions&,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (uri.path().empty()) {
      throw std::invalid_argument("device '" + uri.text() + "': replay needs a motion.tsv path");
    }
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    return std::make_unique<ReplaySource>(uri, ctx);
  };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions& o) {
    return o.text("pace") == "realtime";
  };
  return s;
}

}  // namespace chaserig::acquisition
