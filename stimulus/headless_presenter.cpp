// Headless presentation: schedule times are the onset stamps; two cursors let the event log and
// the simulated subject consume the same onsets independently.
#include "stimulus/headless_presenter.hpp"

#include "acquisition/clock.hpp"

namespace chaserig::stimulus {

HeadlessPresenter::HeadlessPresenter(std::vector<ScheduledTarget> schedule,
                                     calibration::DisplayGeometry display)
    : schedule_(std::move(schedule)), display_(display) {}

void HeadlessPresenter::start(TimeNs session_start_ns) {
  start_ns_ = session_start_ns;
  shown_.clear();
  taken_ = fed_ = 0;
}

void HeadlessPresenter::update(TimeNs now) {
  while (shown_.size() < schedule_.size()) {
    const ScheduledTarget& s = schedule_[shown_.size()];
    const TimeNs at = start_ns_ + acquisition::ns_from_seconds(s.onset_s);
    if (at > now) break;
    const auto px = display_.px_from_m(s.x_m, s.y_m);
    shown_.push_back({s.index, at, std::nullopt, s.x_m, s.y_m, px[0], px[1]});
  }
}

std::vector<Onset> HeadlessPresenter::take_onsets() {
  std::vector<Onset> out(shown_.begin() + static_cast<std::ptrdiff_t>(taken_), shown_.end());
  taken_ = shown_.size();
  return out;
}

void HeadlessPresenter::targets_shown_until(TimeNs t, std::vector<acquisition::ShownTarget>& out) {
  update(t);
  for (; fed_ < shown_.size() && shown_[fed_].time_ns <= t; ++fed_) {
    out.push_back({shown_[fed_].index, shown_[fed_].time_ns, {shown_[fed_].x_m, shown_[fed_].y_m}});
  }
}

}  // namespace chaserig::stimulus
