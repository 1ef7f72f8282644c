// The simulated subject: the fitting library's ChasingSubject drives the fingertip; this adds
// sampling on the rig clock, sensor noise, occlusions and transport drops, and the ground truth.
#include "acquisition/sim/sim_source.hpp"

#include <cmath>
#include <iostream>
#include <utility>

#include "acquisition/dataset/file_io.hpp"
#include "acquisition/sim/capture_frame.hpp"
#include "acquisition/sim/sim_truth.hpp"
#include "fitting/chasing_subject.hpp"
#include "fitting/core/random.hpp"

namespace chaserig::acquisition {
namespace {

struct SimOptions {
  double rate_hz = 240.0;
  double noise_mm = 0.5;
  std::uint64_t seed = 1;
  std::string model_path;
  double hover_mm = 20.0;
  double dropout = 0.0;  // chance per sample that an occlusion (n/a samples) starts
  double dropout_ms = 20.0;
  double drop = 0.0;   // chance per sample of a transport drop (a sequence gap)
  CaptureFrame frame;  // positions are reported in this frame; the truth stays in the screen's
  bool frame_is_screen = true;
};

class SimSource final : public Source {
 public:
  SimSource(const DeviceUri& uri, const SourceContext& ctx, SimOptions o)
      : ctx_(ctx),
        opt_(std::move(o)),
        params_(opt_.model_path.empty() ? fitting::ModelParams{}
                                        : fitting::load_model(opt_.model_path)),
        subject_(params_, opt_.seed, hand_start(ctx, opt_)),
        noise_rng_(opt_.seed ^ 0x9e3779b97f4a7c15ULL) {
    info_.uri = uri.text();
    info_.scheme = "sim";
    info_.tracking_system = "sim";
    info_.manufacturer = "ChaseRig";
    info_.model = "simulated subject (Shimizu-Mitake-Hasegawa chasing model)";
    info_.nominal_rate_hz = opt_.rate_hz;
    info_.live = false;
    info_.position_frame = opt_.frame_is_screen ? PositionFrame::Screen : PositionFrame::Capture;
    if (ctx.output) {
      info_.ground_truth = ctx.output->paths("sim").sim_truth_json();
    }
  }
  ~SimSource() override {
    try {
      stop();
    } catch (...) {
      // stop() reports a failed truth write when called explicitly.
    }
  }

  const SourceInfo& info() const override { return info_; }

  void start(TimeNs origin_ns) override {
    t0_ = origin_ns;
    k_ = 0;
    if (ctx_.output && !truth_ && !stopped_) {
      const SessionPaths paths = ctx_.output->paths("sim");
      truth_ = std::make_unique<SimTruthWriter>(
          paths, params_, subject_.initial_hand(),
          SimTruthInfo{opt_.seed, opt_.rate_hz, opt_.noise_mm, opt_.hover_mm});
      subject_.on_reach_planned([this](const fitting::PlannedReach& r) {
        if (truth_) keep_truth([&] { truth_->add_reach(r); });
      });
    }
    started_ = true;
  }

  ReadStatus read(Sample& out, TimeNs timeout_ns) override {
    if (!started_) return ReadStatus::Error;
    for (;;) {
      const TimeNs t = t0_ + ns_from_seconds(static_cast<double>(k_) / opt_.rate_hz);
      const TimeNs now = ctx_.clock->now();
      if (t > now + timeout_ns) {
        ctx_.clock->sleep_until(now + timeout_ns);
        return ReadStatus::Timeout;
      }
      ctx_.clock->sleep_until(t);
      const std::uint64_t seq = k_++;
      const double t_s = seconds_from_ns(t - t0_);
      watch_targets(t);
      const Vec3 p = subject_.position_at(t_s);
      // Every random draw happens for every sample, so options change only what they govern.
      const double sd_m = opt_.noise_mm * 1e-3;
      const double n0 = noise_rng_.normal(0.0, sd_m), n1 = noise_rng_.normal(0.0, sd_m),
                   n2 = noise_rng_.normal(0.0, sd_m);
      const double u_drop = noise_rng_.uniform(0.0, 1.0), u_occl = noise_rng_.uniform(0.0, 1.0);
      if (u_drop < opt_.drop) continue;
      if (t_s >= occluded_until_s_ && u_occl < opt_.dropout) {
        occluded_until_s_ = t_s + opt_.dropout_ms * 1e-3;
      }
      out.host_time_ns = t;
      out.device_time_ns = std::nullopt;
      out.sequence = seq;
      out.valid = t_s >= occluded_until_s_;
      const Vec3 c = opt_.frame.from_screen(p);
      out.position_m = {c[0] + n0, c[1] + n1, c[2] + n2};
      return ReadStatus::Ok;
    }
  }

  void stop() override {
    if (!started_ || stopped_) return;
    stopped_ = true;
    subject_.on_reach_planned(nullptr);
    if (truth_) std::exchange(truth_, nullptr)->finish();
  }

 private:
  static Vec3 hand_start(const SourceContext& ctx, const SimOptions& o) {
    return {ctx.rest_position_m[0], ctx.rest_position_m[1], o.hover_mm * 1e-3};
  }

  // A truth that cannot be written (a full disk) must not end the recording: it stops where it
  // failed, its parts stay on disk for `chaserig recover`, and the operator is told.
  template <typename Write>
  void keep_truth(const Write& write) {
    try {
      write();
    } catch (const std::runtime_error& e) {
      std::cerr << "chaserig: warning: ground truth stopped: " << e.what() << "\n";
      truth_.reset();
    }
  }

  void watch_targets(TimeNs t) {
    if (!ctx_.targets) return;
    pending_.clear();
    ctx_.targets->targets_shown_until(t, pending_);
    for (const auto& g : pending_) {
      const Vec3 pos{g.position_m[0], g.position_m[1], opt_.hover_mm * 1e-3};
      const double onset_s = seconds_from_ns(g.onset_ns - t0_);
      subject_.show_target(g.index, onset_s, pos);
      if (truth_) keep_truth([&] { truth_->add_target({g.index, onset_s, pos}); });
    }
  }

  SourceContext ctx_;
  SimOptions opt_;
  SourceInfo info_;
  fitting::ModelParams params_;
  fitting::ChasingSubject subject_;
  Rng noise_rng_;
  std::vector<ShownTarget> pending_;
  std::unique_ptr<SimTruthWriter> truth_;  // streams reaches and targets as they happen
  TimeNs t0_ = 0;
  std::uint64_t k_ = 0;
  double occluded_until_s_ = -1.0;
  bool started_ = false, stopped_ = false;
};

}  // namespace

std::vector<DeviceOption> sim_options() {
  constexpr double kBig = 1e4;
  std::vector<DeviceOption> o = {
      number_option("rate", 240, 1, 10000, "Hz", "sampling rate"),
      number_option("noise_mm", 0.5, 0, 100, "mm", "Gaussian sensor noise per axis (sd)"),
      integer_option("seed", std::nullopt, 0, INT64_MAX, "random seed of the subject and noise"),
      text_option("model", "", "model JSON file (chaserig model fit writes one)"),
      number_option("hover_mm", 20, 0, 1000, "mm", "fingertip distance in front of the screen"),
      number_option("dropout", 0, 0, 1, "", "chance per sample that the marker is lost (n/a)"),
      number_option("dropout_ms", 20, 0, 10000, "ms", "how long a marker loss lasts"),
      number_option("drop", 0, 0, 0.99, "", "chance per sample of a transport drop (a gap)"),
      number_option("frame_x_mm", 0, -kBig, kBig, "mm",
                    "capture frame origin in the screen frame, x (an uncalibrated tracker)"),
      number_option("frame_y_mm", 0, -kBig, kBig, "mm", "capture frame origin, y"),
      number_option("frame_z_mm", 0, -kBig, kBig, "mm", "capture frame origin, z"),
      number_option("frame_rx_deg", 0, -360, 360, "deg",
                    "capture frame rotation about the screen's x axis"),
      number_option("frame_ry_deg", 0, -360, 360, "deg", "then about y"),
      number_option("frame_rz_deg", 0, -360, 360, "deg", "then about z"),
  };
  o[2].default_note = "the run's --seed";
  o[3].default_note = "the paper's parameters";
  return o;
}

DeviceScheme sim_scheme() {
  DeviceScheme s;
  s.scheme = "sim";
  s.summary = "simulated subject chasing the presenter's targets (generative model)";
  s.example = "sim:?rate=240&noise_mm=0.5&seed=7";
  s.options = sim_options();
  s.open = [](const DeviceUri& uri, const DeviceOptions& opt,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    SimOptions o;
    o.rate_hz = opt.number("rate");
    o.noise_mm = opt.number("noise_mm");
    o.seed = static_cast<std::uint64_t>(
        opt.given_integer("seed").value_or(static_cast<std::int64_t>(ctx.seed)));
    o.model_path = opt.text("model");
    o.hover_mm = opt.number("hover_mm");
    o.dropout = opt.number("dropout");
    o.dropout_ms = opt.number("dropout_ms");
    o.drop = opt.number("drop");
    constexpr double kDeg = M_PI / 180.0;
    const Vec3 origin{1e-3 * opt.number("frame_x_mm"), 1e-3 * opt.number("frame_y_mm"),
                      1e-3 * opt.number("frame_z_mm")};
    const std::array<double, 3> angles{kDeg * opt.number("frame_rx_deg"),
                                       kDeg * opt.number("frame_ry_deg"),
                                       kDeg * opt.number("frame_rz_deg")};
    o.frame = CaptureFrame(origin, angles[0], angles[1], angles[2]);
    o.frame_is_screen = origin == Vec3{0, 0, 0} && angles == std::array<double, 3>{};
    if (!ctx.clock) throw std::invalid_argument("sim: needs a rig clock");
    return std::make_unique<SimSource>(uri, ctx, o);
  };
  s.discover = [] { return std::vector<FoundDevice>{{"sim:", "the simulated subject"}}; };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions&) { return false; };
  // A killed run leaves its ground truth in parts: assembled from what reached the disk.
  s.recover = [](const SessionPaths& p) {
    return finish_sim_truth(p) ? std::vector<std::filesystem::path>{p.sim_truth_json()}
                               : std::vector<std::filesystem::path>{};
  };
  return s;
}

}  // namespace chaserig::acquisition
