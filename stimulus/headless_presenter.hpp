// The headless presenter: "shows" each scheduled target at exactly its scheduled time on the rig
// clock, with no window. Used for simulation, replay, tests, and machines without a display.
#pragma once

#include "stimulus/presenter.hpp"

namespace chaserig::stimulus {

class HeadlessPresenter final : public Presenter {
 public:
  HeadlessPresenter(std::vector<ScheduledTarget> schedule, calibration::DisplayGeometry display);

  void start(TimeNs session_start_ns) override;
  void update(TimeNs now) override;
  std::vector<Onset> take_onsets() override;
  void targets_shown_until(TimeNs t, std::vector<acquisition::ShownTarget>& out) override;

 private:
  std::vector<ScheduledTarget> schedule_;
  calibration::DisplayGeometry display_;
  TimeNs start_ns_ = 0;
  std::size_t shown_ = 0;       // scheduled targets shown so far
  std::vector<Onset> untaken_;  // shown since the last take_onsets(), so memory stays bounded
  std::size_t fed_ = 0;         // scheduled targets handed to the target feed
};

}  // namespace chaserig::stimulus
