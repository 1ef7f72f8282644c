// Fault injection around the sim: driver. Each fault fires once at its time (seconds since
// start); the inner simulated subject keeps running, so what the rig records around it is known.
#include "acquisition/fault/fault_source.hpp"

#include <limits>

#include "acquisition/sim/sim_source.hpp"

namespace chaserig::acquisition {
namespace {

struct FaultPlan {
  double stall_at = -1, stall_s = 1.0, disconnect_at = -1, backwards_at = -1, nan_at = -1,
         inf_at = -1, range_at = -1, end_at = -1;
  bool reconnect = true;
};

class FaultSource final : public Source {
 public:
  FaultSource(std::unique_ptr<Source> inner, const SourceContext& ctx, FaultPlan plan,
              const std::string& uri)
      : inner_(std::move(inner)), clock_(ctx.clock), plan_(plan) {
    info_ = inner_->info();
    info_.uri = uri;
    info_.scheme = "fault";
    info_.tracking_system = "fault";
    info_.model = "simulated subject behind a faulty device";
  }
  const SourceInfo& info() const override { return info_; }
  void start(TimeNs origin_ns) override {
    if (disconnected_ && !plan_.reconnect) throw std::runtime_error("fault: device is gone");
    if (!started_) {
      inner_->start(origin_ns);
      t0_ = origin_ns;
      started_ = true;
    }
    disconnected_ = false;
  }
  void stop() override { inner_->stop(); }
  std::string error() const override { return "fault: device disconnected (injected)"; }

  ReadStatus read(Sample& out, TimeNs timeout_ns) override {
    if (disconnected_) return ReadStatus::Error;
    const double t = seconds_from_ns(clock_->now() - t0_);
    if (due(plan_.end_at, t)) return ReadStatus::EndOfStream;
    if (due(plan_.disconnect_at, t)) {
      plan_.disconnect_at = -1;
      disconnected_ = true;
      return ReadStatus::Error;
    }
    if (due(plan_.stall_at, t)) {
      // Silence: the inner device's samples in the stall are lost, as from a hung driver.
      const TimeNs until = t0_ + ns_from_seconds(plan_.stall_at + plan_.stall_s);
      if (clock_->now() + timeout_ns < until) {
        clock_->sleep_until(clock_->now() + timeout_ns);
        return ReadStatus::Timeout;
      }
      plan_.stall_at = -1;
      clock_->sleep_until(until);
      Sample skipped;
      while (inner_->read(skipped, 0) == ReadStatus::Ok && skipped.host_time_ns < until) {
      }
    }
    const ReadStatus st = inner_->read(out, timeout_ns);
    if (st != ReadStatus::Ok) return st;
    const double ts = seconds_from_ns(out.host_time_ns - t0_);
    if (due(plan_.backwards_at, ts)) {
      plan_.backwards_at = -1;
      out.host_time_ns -= 50'000'000;
    }
    if (due(plan_.nan_at, ts)) {
      plan_.nan_at = -1;
      out.position_m[0] = std::numeric_limits<double>::quiet_NaN();
    }
    if (due(plan_.inf_at, ts)) {
      plan_.inf_at = -1;
      out.position_m[1] = std::numeric_limits<double>::infinity();
    }
    if (due(plan_.range_at, ts)) {
      plan_.range_at = -1;
      out.position_m[2] = 1e6;
    }
    return st;
  }

 private:
  static bool due(double at, double t) { return at >= 0 && t >= at; }

  std::unique_ptr<Source> inner_;
  Clock* clock_;
  FaultPlan plan_;
  SourceInfo info_;
  TimeNs t0_ = 0;
  bool started_ = false, disconnected_ = false;
};

}  // namespace

DeviceScheme fault_scheme() {
  DeviceScheme s;
  s.scheme = "fault";
  s.summary = "a simulated subject behind a device that fails on schedule (for testing)";
  s.example = "fault:?stall_at=2&stall_s=1&nan_at=3&disconnect_at=5";
  constexpr double kMax = 1e7;
  auto at = [&](const char* name, const char* help) {
    DeviceOption o = number_option(name, -1, 0, kMax, "s", help);
    o.default_note = "never";
    return o;
  };
  s.options = {
      at("stall_at", "start of a silence"),
      number_option("stall_s", 1, 0, kMax, "s", "length of the silence"),
      at("disconnect_at", "the device disconnects"),
      integer_option("reconnect", 1, 0, 1, "1: the device can be reopened after a disconnect"),
      at("backwards_at", "one sample's time jumps 50 ms back"),
      at("nan_at", "one sample's x is NaN"),
      at("inf_at", "one sample's y is infinite"),
      at("range_at", "one sample's z is 1000 km"),
      at("end_at", "the stream ends"),
  };
  const std::vector<DeviceOption> sim = sim_options();
  s.options.insert(s.options.end(), sim.begin(), sim.end());
  s.open = [sim](const DeviceUri& uri, const DeviceOptions& opt,
                 const SourceContext& ctx) -> std::unique_ptr<Source> {
    FaultPlan p;
    p.stall_at = opt.number("stall_at");
    p.stall_s = opt.number("stall_s");
    p.disconnect_at = opt.number("disconnect_at");
    p.reconnect = opt.integer("reconnect") == 1;
    p.backwards_at = opt.number("backwards_at");
    p.nan_at = opt.number("nan_at");
    p.inf_at = opt.number("inf_at");
    p.range_at = opt.number("range_at");
    p.end_at = opt.number("end_at");
    // The simulated subject inside gets the sim: options that were given.
    auto inner = sim_scheme().open(uri, opt.restricted_to(sim), ctx);
    return std::make_unique<FaultSource>(std::move(inner), ctx, p, uri.text());
  };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions&) { return false; };
  return s;
}

}  // namespace chaserig::acquisition
