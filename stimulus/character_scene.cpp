// The model sees each target at the flip that showed it (as the simulated subject does), and the
// arm is posed by analytic two-link inverse kinematics from the model's hand position.
#include "stimulus/character_scene.hpp"

#include <algorithm>
#include <cmath>

#include "stimulus/gl_draw.hpp"

namespace chaserig::stimulus {

namespace {
constexpr Rgb kArmColour{90, 140, 220};
constexpr Rgb kBackground{20, 20, 28};
constexpr double kTargetDiameter_m = 0.03;
}  // namespace

ArmPose arm_pose(Point2m s, double l1, double l2, Point2m h) {
  const double dx = h[0] - s[0], dy = h[1] - s[1];
  const double reach = std::clamp(std::hypot(dx, dy), std::abs(l1 - l2) + 1e-9, l1 + l2 - 1e-9);
  const double a = std::atan2(dy, dx);
  const double cos_shoulder = (l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach);
  const double b = a - std::acos(std::clamp(cos_shoulder, -1.0, 1.0));
  ArmPose p;
  p.shoulder = s;
  p.elbow = {s[0] + l1 * std::cos(b), s[1] + l1 * std::sin(b)};
  p.hand = {s[0] + reach * std::cos(a), s[1] + reach * std::sin(a)};
  return p;
}

CharacterScene::CharacterScene(GlWindow& window, calibration::DisplayGeometry display,
                               const fitting::ModelParams& model, std::uint64_t seed,
                               acquisition::Clock& clock)
    : window_(window),
      display_(display),
      clock_(clock),
      subject_(model, seed, {display.width_m / 2, display.height_m / 2, 0.0}),
      t0_(clock.now()) {
  target_ = hand_ = display.centre_m();
}

bool CharacterScene::step() {
  for (const InputEvent& e : window_.poll_events()) {
    if (e.kind == InputEvent::Kind::Key && e.pressed && e.key == Key::Escape) quit_ = true;
    if (e.kind == InputEvent::Kind::MouseButton) dragging_ = e.pressed;
    if ((e.kind == InputEvent::Kind::MouseButton && e.pressed) ||
        (e.kind == InputEvent::Kind::CursorMove && dragging_)) {
      const auto m = display_.m_from_px(e.u_px, e.v_px);
      moved_ = Point2m{std::clamp(m[0], 0.0, display_.width_m),
                       std::clamp(m[1], 0.0, display_.height_m)};
    }
  }
  if (quit_ || window_.close_requested()) return false;
  const bool changed = moved_.has_value();
  if (changed) target_ = *moved_;
  moved_.reset();

  const double t_s = acquisition::seconds_from_ns(clock_.now() - t0_);
  const Vec3 hand = subject_.position_at(t_s);
  hand_ = {hand[0], hand[1]};

  const double px_per_m = display_.width_px / display_.width_m;
  const Point2m shoulder{display_.width_m / 2, 0.0};
  const double link_m = 0.6 * std::hypot(display_.width_m / 2, display_.height_m);
  const ArmPose pose = arm_pose(shoulder, link_m, link_m, hand_);
  auto px = [&](Point2m m) { return display_.px_from_m(m[0], m[1]); };
  begin_frame(display_.width_px, display_.height_px, kBackground);
  const double target_r = kTargetDiameter_m / 2 * px_per_m;
  fill_ring(px(target_)[0], px(target_)[1], target_r * 0.8, target_r, kTargetColour);
  const double arm_px = 0.025 * px_per_m;
  fill_bar(px(pose.shoulder), px(pose.elbow), arm_px, kArmColour);
  fill_bar(px(pose.elbow), px(pose.hand), arm_px * 0.8, kArmColour);
  fill_disc(px(pose.elbow)[0], px(pose.elbow)[1], arm_px * 0.6, kArmColour);
  fill_disc(px(pose.hand)[0], px(pose.hand)[1], arm_px * 0.7, kHandColour);
  if (capture_) last_frame_ = window_.read_back_buffer();
  const FlipStamp flip = window_.flip(clock_);
  if (changed) {
    subject_.show_target(next_index_++, acquisition::seconds_from_ns(flip.time_ns - t0_),
                         {target_[0], target_[1], 0.0});
  }
  return true;
}

}  // namespace chaserig::stimulus
