// The two point screens, and the target feed they share.
#include "experiments/point_screens.hpp"

namespace chaserig::experiments {

void PointScreen::targets_shown_until(acquisition::TimeNs t,
                                      std::vector<acquisition::ShownTarget>& out) {
  shown_.targets_shown_until(t, out);
}

void PointScreen::shown(int index, acquisition::TimeNs onset_ns, double x_m, double y_m) {
  shown_.publish({index, onset_ns, {x_m, y_m}});
}

acquisition::TimeNs HeadlessPointScreen::show(int index, double x_m, double y_m) {
  const acquisition::TimeNs now = clock_.now();
  shown(index, now, x_m, y_m);
  return now;
}

WindowPointScreen::WindowPointScreen(std::unique_ptr<stimulus::GlWindow> window,
                                     const calibration::DisplayGeometry& display,
                                     acquisition::Clock& clock)
    : window_(std::move(window)), screen_(*window_, display, clock) {}

acquisition::TimeNs WindowPointScreen::show(int index, double x_m, double y_m) {
  x_m_ = x_m;
  y_m_ = y_m;
  const stimulus::FlipStamp flip = screen_.show_point(x_m, y_m);
  shown(index, flip.time_ns, x_m, y_m);
  return flip.time_ns;
}

PointScreen::Operator WindowPointScreen::refresh() {
  screen_.show_point(x_m_, y_m_);
  Operator op = window_->close_requested() ? Operator::Cancel : Operator::None;
  for (const auto& e : screen_.poll_events()) {
    if (e.kind != stimulus::InputEvent::Kind::Key || !e.pressed) continue;
    if (e.key == stimulus::Key::Escape) op = Operator::Cancel;
    if (e.key == stimulus::Key::Space && op == Operator::None) op = Operator::Skip;
  }
  return op;
}

}  // namespace chaserig::experiments
