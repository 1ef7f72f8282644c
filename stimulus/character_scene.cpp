// The model sees each target at the flip that showed it (as the simulated subject does); the arm
// is posed in 3-D by fitting::solve_arm, as the BVH export poses it, and drawn as seen from the
// subject: projected onto the screen plane.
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

CharacterScene::CharacterScene(GlWindow& window, calibration::DisplayGeometry display,
                               const fitting::ModelParams& model, std::uint64_t seed,
                               acquisition::Clock& clock, CharacterOptions options)
    : window_(window),
      display_(display),
      clock_(clock),
      options_(std::move(options)),
      shoulder_m_(options_.shoulder_m.value_or(
          fitting::default_shoulder(display.width_m, display.height_m))),
      subject_(model, seed, {display.width_m / 2, display.height_m / 2, 0.0}),
      t0_(clock.now()) {
  target_ = hand_ = display.centre_m();
  if (!options_.schedule.empty()) end_s_ = options_.schedule.back().onset_s + 2.0;
  if (options_.path && !options_.path->t_s.empty()) {
    end_s_ = std::max(end_s_, options_.path->t_s.back());
  }
}

void CharacterScene::read_input() {
  for (const InputEvent& e : window_.poll_events()) {
    if (e.kind == InputEvent::Kind::Key && e.pressed && e.key == Key::Escape) quit_ = true;
    const bool press = e.kind == InputEvent::Kind::MouseButton && e.pressed;
    if (!press && e.kind != InputEvent::Kind::CursorMove) continue;
    const auto m = display_.m_from_px(e.u_px, e.v_px);
    const Point2m p{std::clamp(m[0], 0.0, display_.width_m),
                    std::clamp(m[1], 0.0, display_.height_m)};
    const Point2m last = moved_.value_or(target_);
    if (press || std::hypot(p[0] - last[0], p[1] - last[1]) >= options_.mouse_step_m) moved_ = p;
  }
}

Vec3 CharacterScene::fingertip_at(double t_s) {
  if (!options_.path) return subject_.position_at(t_s);
  const CharacterPath& path = *options_.path;
  // The last valid sample at or before t; between two valid samples, the line between them.
  while (path_index_ + 1 < path.t_s.size() && path.t_s[path_index_ + 1] <= t_s) ++path_index_;
  const std::size_t i = path_index_;
  if (i >= path.t_s.size() || !path.valid[i]) return {hand_[0], hand_[1], 0.0};
  if (i + 1 < path.t_s.size() && path.valid[i + 1] && t_s > path.t_s[i]) {
    const double w = std::min(1.0, (t_s - path.t_s[i]) / (path.t_s[i + 1] - path.t_s[i]));
    return path.position_m[i] + w * (path.position_m[i + 1] - path.position_m[i]);
  }
  return path.position_m[i];
}

bool CharacterScene::step() {
  read_input();
  if (quit_ || window_.close_requested()) return false;
  const double t_s = acquisition::seconds_from_ns(clock_.now() - t0_);
  const bool replay = !options_.schedule.empty() || options_.path.has_value();
  if (replay && t_s > end_s_) return false;
  bool changed = false;
  if (options_.schedule.empty()) {
    changed = moved_.has_value();
    if (changed) target_ = *moved_;
  } else if (static_cast<std::size_t>(next_index_) < options_.schedule.size() &&
             options_.schedule[static_cast<std::size_t>(next_index_)].onset_s <= t_s) {
    target_ = options_.schedule[static_cast<std::size_t>(next_index_)].position_m;
    changed = true;
  }
  moved_.reset();

  pose_ = fitting::solve_arm(shoulder_m_, options_.arm, fingertip_at(t_s), options_.pole);
  hand_ = {pose_.fingertip[0], pose_.fingertip[1]};
  draw();
  const FlipStamp flip = window_.flip(clock_);
  if (changed) {
    subject_.show_target(next_index_++, acquisition::seconds_from_ns(flip.time_ns - t0_),
                         {target_[0], target_[1], 0.0});
  }
  return true;
}

void CharacterScene::draw() {
  const double px_per_m = display_.width_px / display_.width_m;
  auto px = [&](const Vec3& m) { return display_.px_from_m(m[0], m[1]); };
  begin_frame(display_.width_px, display_.height_px, kBackground);
  const auto target_px = display_.px_from_m(target_[0], target_[1]);
  const double target_r = kTargetDiameter_m / 2 * px_per_m;
  fill_ring(target_px[0], target_px[1], target_r * 0.8, target_r, kTargetColour);
  const double arm_px = 0.025 * px_per_m;
  fill_bar(px(pose_.shoulder), px(pose_.elbow), arm_px, kArmColour);
  fill_bar(px(pose_.elbow), px(pose_.wrist), arm_px * 0.8, kArmColour);
  fill_bar(px(pose_.wrist), px(pose_.fingertip), arm_px * 0.5, kArmColour);
  fill_disc(px(pose_.elbow)[0], px(pose_.elbow)[1], arm_px * 0.6, kArmColour);
  fill_disc(px(pose_.wrist)[0], px(pose_.wrist)[1], arm_px * 0.45, kArmColour);
  fill_disc(px(pose_.fingertip)[0], px(pose_.fingertip)[1], arm_px * 0.7, kHandColour);
  if (capture_) last_frame_ = window_.read_back_buffer();
}

}  // namespace chaserig::stimulus
