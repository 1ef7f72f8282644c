// The capture loop: per target, wait for movement, then for a still window; time-outs skip.
#include "experiments/point_capture.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>

#include "acquisition/interrupt.hpp"
#include "experiments/commands.hpp"

namespace chaserig::experiments {
namespace acq = acquisition;
namespace cal = calibration;

namespace {

constexpr acq::TimeNs kReadTimeout = 100'000'000;  // 0.1 s: time-outs are noticed promptly
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Outcome { Captured, Skipped, Cancelled };

// One target's state: first the wait for the fingertip to leave where it was, then the window.
class TargetWatch {
 public:
  TargetWatch(const PointCaptureOptions& options) : options_(options) {}

  // Feeds one admitted sample; the still point once the target has been held.
  std::optional<cal::StillPoint> add(const acq::Sample& s) {
    const Vec3 p = s.valid ? Vec3{s.position_m} : Vec3{kNaN, kNaN, kNaN};
    if (!moved_) {
      if (!s.valid) return std::nullopt;
      if (!has_start_) start_ = p, has_start_ = true;
      if (1e3 * norm(p - start_) < options_.min_move_mm) {
        return std::nullopt;
      }
      moved_ = true;
    }
    window_.push_back({s.host_time_ns, p});
    // Only the trailing window matters; keep a little more so its start is always covered.
    const auto keep_ns = static_cast<acq::TimeNs>(2e9 * options_.still.window_s);
    auto first = window_.begin();
    while (window_.end() - first > 1 && s.host_time_ns - (first + 1)->time_ns > keep_ns) ++first;
    window_.erase(window_.begin(), first);
    return cal::still_average(window_, options_.still);
  }

 private:
  const PointCaptureOptions& options_;
  Vec3 start_{};  // where the fingertip was when the target appeared
  bool has_start_ = false;
  bool moved_ = false;
  std::vector<cal::TimedPoint> window_;
};

}  // namespace

PointCapture capture_points(acq::Pipeline& pipeline, acq::Clock& clock, PointScreen& screen,
                            const std::vector<std::array<double, 2>>& targets,
                            const PointCaptureOptions& options, std::ostream& progress) {
  PointCapture result;
  progress << std::fixed << std::setprecision(1);
  const auto timeout_ns = acq::ns_from_seconds(options.timeout_s);
  std::vector<acq::Delivered> batch;
  for (size_t i = 0; i < targets.size() && !result.cancelled; ++i) {
    const auto [x, y] = targets[i];
    const int index = static_cast<int>(i);
    progress << "target " << i + 1 << "/" << targets.size() << " at (" << 1e3 * x << ", " << 1e3 * y
             << ") mm: move the fingertip onto it and hold still\n";
    const acq::TimeNs onset = screen.show(index, x, y);
    const acq::TimeNs deadline = onset + timeout_ns;
    TargetWatch watch(options);
    cal::StillPoint held;  // valid once outcome is Captured
    Outcome outcome = Outcome::Skipped;
    bool operator_skipped = false;
    auto where = [&] {
      return " at target " + std::to_string(i + 1) + " of " + std::to_string(targets.size());
    };
    for (bool done = false; !done;) {
      if (acq::interrupt_requested()) {
        outcome = Outcome::Cancelled;
        break;
      }
      switch (screen.refresh()) {
        case PointScreen::Operator::Cancel:
          outcome = Outcome::Cancelled;
          done = true;
          continue;
        case PointScreen::Operator::Skip:
          operator_skipped = true;
          done = true;
          continue;
        case PointScreen::Operator::None:
          break;
      }
      // A window turn takes what has arrived; otherwise one sample (or time-out) per turn.
      batch.clear();
      const acq::PipelineState state = pipeline.poll(batch, screen.paces_loop() ? 0 : kReadTimeout);
      for (const acq::Delivered& d : batch) {
        const acq::Sample& s = d.sample;
        if (s.host_time_ns < onset) continue;
        if (s.host_time_ns >= deadline) {
          done = true;
          break;
        }
        if (const auto still = watch.add(s)) {
          held = *still;
          outcome = Outcome::Captured;
          done = true;
          break;
        }
      }
      if (done) break;
      if (state == acq::PipelineState::Ended) {
        throw CommandFailed("the device's stream ended" + where(), kExitDevice);
      }
      if (state == acq::PipelineState::Failed) {
        throw CommandFailed(pipeline.end_reason() + where(), kExitDevice);
      }
      if (clock.now() >= deadline) done = true;
    }
    if (outcome == Outcome::Captured) {
      result.pairs.push_back({held.mean_m, {x, y, 0.0}});
      result.captured.push_back(index);
      progress << "  captured: " << held.samples << " samples, spread " << std::setprecision(2)
               << held.spread_mm << std::setprecision(1) << " mm\n";
    } else if (outcome == Outcome::Skipped) {
      result.skipped.push_back(index);
      progress << "  skipped: ";
      if (operator_skipped) {
        progress << "by the operator\n";
      } else {
        progress << "not held still within " << options.timeout_s << " s\n";
      }
    } else {
      result.cancelled = true;
      progress << (acq::interrupt_requested() ? "  interrupted by signal\n"
                                              : "  cancelled by the operator\n");
    }
  }
  result.faults = pipeline.faults();
  return result;
}

}  // namespace chaserig::experiments
