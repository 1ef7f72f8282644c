// Replays motion.tsv rows through the Source interface: each row's latency becomes its host time
// relative to the replay's start, so recording a replay reproduces the original samples.
#include "acquisition/replay/replay_source.hpp"

#include <stdexcept>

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
  }

  const SourceInfo& info() const override { return info_; }
  void start() override {
    t0_ = clock_->now();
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
    out.host_time_ns = t;
    out.device_time_ns = recorded;
    out.sequence = next_;
    out.valid = recording_.valid[next_];
    out.position_m = recording_.finger_m[next_];
    ++next_;
    return ReadStatus::Ok;
  }

  const MotionRecording& recording() const { return recording_; }

 private:
  Clock* clock_;
  SourceInfo info_;
  MotionRecording recording_;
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
  s.options = {{"pace", "asap", "asap: as fast as possible; realtime: at the recorded pace"}};
  s.open = [](const DeviceUri& uri, const SourceContext& ctx) -> std::unique_ptr<Source> {
    uri.get_choice("pace", {"asap", "realtime"});
    if (uri.path().empty()) {
      throw std::invalid_argument("device '" + uri.text() + "': replay needs a motion.tsv path");
    }
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    return std::make_unique<ReplaySource>(uri, ctx);
  };
  s.discover = [] { return std::vector<std::string>{}; };
  s.paced_by_world = [](const DeviceUri& uri) {
    return uri.get_choice("pace", {"asap", "realtime"}) == "realtime";
  };
  return s;
}

}  // namespace chaserig::acquisition
