// What shows point-calibration targets: the stimulus window, or nothing (headless: only the
// simulated subject, through its target feed, sees them). Both tell the source what was shown.
#pragma once

#include <memory>
#include <vector>

#include "acquisition/clock.hpp"
#include "acquisition/target_feed.hpp"
#include "stimulus/calibration_screen.hpp"

namespace chaserig::experiments {

class PointScreen : public acquisition::TargetFeed {
 public:
  enum class Operator { None, Skip, Cancel };  // Space skips a target, Esc cancels
  // Shows target `index` from now on; returns the rig time of the frame that showed it.
  virtual acquisition::TimeNs show(int index, double x_m, double y_m) = 0;
  // Keeps the target on screen one more turn (one frame in a window); what the operator asked.
  virtual Operator refresh() = 0;
  // True when refresh() waits for the display: the caller then drains the source without waiting.
  virtual bool paces_loop() const = 0;

  void targets_shown_until(acquisition::TimeNs t,
                           std::vector<acquisition::ShownTarget>& out) override;

 protected:
  void shown(int index, acquisition::TimeNs onset_ns, double x_m, double y_m);

 private:
  acquisition::PublishedTargets shown_;  // locked: a live source reads it on its own thread
};

class HeadlessPointScreen final : public PointScreen {
 public:
  explicit HeadlessPointScreen(acquisition::Clock& clock) : clock_(clock) {}
  acquisition::TimeNs show(int index, double x_m, double y_m) override;
  Operator refresh() override { return Operator::None; }
  bool paces_loop() const override { return false; }

 private:
  acquisition::Clock& clock_;
};

class WindowPointScreen final : public PointScreen {
 public:
  WindowPointScreen(std::unique_ptr<stimulus::GlWindow> window,
                    const calibration::DisplayGeometry& display, acquisition::Clock& clock);
  acquisition::TimeNs show(int index, double x_m, double y_m) override;
  Operator refresh() override;
  bool paces_loop() const override { return true; }
  stimulus::GlWindow& window() { return *window_; }

 private:
  std::unique_ptr<stimulus::GlWindow> window_;
  stimulus::CalibrationScreen screen_;
  double x_m_ = 0.0, y_m_ = 0.0;
};

}  // namespace chaserig::experiments
