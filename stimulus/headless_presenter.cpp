// Headless presentation: schedule times are the onset stamps; the event log takes onsets as they
// are shown and the simulated subject reads the schedule with its own cursor, independently.
#include "stimulus/headless_presenter.hpp"

#include <utility>

#include "acquisition/clock.hpp"

namespace chaserig::stimulus {

namespace {
TimeNs onset_ns(TimeNs start_ns, const ScheduledTarget& s) {
  return start_ns + acquisition::ns_from_seconds(s.onset_s);
}
}  // namespace

HeadlessPresenter::HeadlessPresenter(std::vector<ScheduledTarget> schedule,
                                     calibration::DisplayGeometry display)
    : schedule_(std::move(schedule)), display_(display) {}

void HeadlessPresenter::start(TimeNs session_start_ns) {
  start_ns_ = session_start_ns;
  untaken_.clear();
  shown_ = fed_ = 0;
}

void HeadlessPresenter::update(TimeNs now) {
  for (; shown_ < schedule_.size(); ++shown_) {
    const ScheduledTarget& s = schedule_[shown_];
    const TimeNs at = onset_ns(start_ns_, s);
    if (at > now) break;
    const auto px = display_.px_from_m(s.x_m, s.y_m);
    untaken_.push_back({s.index, at, std::nullopt, s.x_m, s.y_m, px[0], px[1]});
  }
}

std::vector<Onset> HeadlessPresenter::take_onsets() { return std::exchange(untaken_, {}); }

void HeadlessPresenter::targets_shown_until(TimeNs t, std::vector<acquisition::ShownTarget>& out) {
  update(t);
  // Everything due by t is shown now, so the feed reads the schedule with its own cursor.
  for (; fed_ < shown_ && onset_ns(start_ns_, schedule_[fed_]) <= t; ++fed_) {
    const ScheduledTarget& s = schedule_[fed_];
    out.push_back({s.index, onset_ns(start_ns_, s), {s.x_m, s.y_m}});
  }
}

}  // namespace chaserig::stimulus
