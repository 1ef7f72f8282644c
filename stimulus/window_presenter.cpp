// One frame per update(): input, what is due on the schedule clock (which stops while paused),
// draw, flip, stamp. A target change is logged with the flip that first showed it.
#include "stimulus/window_presenter.hpp"

#include <cmath>
#include <string>

#include "acquisition/interrupt.hpp"
#include "stimulus/font_file.hpp"
#include "stimulus/gl_draw.hpp"

namespace chaserig::stimulus {

namespace {

constexpr double kFallbackRefreshHz = 60.0;  // when the video mode reports no rate (Xvfb)
constexpr Rgb kFeedbackColour{255, 200, 0};
constexpr double kCountdownScale = 3.0;  // countdown digits, in text heights
constexpr const char* kPausedText = "Paused: press Space to resume";
constexpr const char* kIntroKeys = "Press Space to start. Space pauses, Esc ends and saves.";

// Light grey on a dark background, dark grey on a light one.
Rgb text_colour_on(Rgb background) {
  const double luma = 0.2126 * background.r + 0.7152 * background.g + 0.0722 * background.b;
  return luma > 128 ? Rgb{40, 40, 40} : Rgb{200, 200, 200};
}

std::string colour_text(Rgb c) {
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c.r, c.g, c.b);
  return s;
}

}  // namespace

WindowPresenter::WindowPresenter(std::unique_ptr<GlWindow> window,
                                 calibration::DisplayGeometry display,
                                 std::vector<ScheduledTarget> schedule,
                                 WindowPresenterOptions options, acquisition::Clock& clock)
    : window_(std::move(window)),
      text_(display, options.text_mm, find_font_file()),
      text_colour_(text_colour_on(options.background)),
      display_(display),
      schedule_(std::move(schedule)),
      options_(options),
      clock_(clock),
      log_(window_->nominal_refresh_hz()) {}

TimeNs WindowPresenter::frame_ns() const {
  const double hz =
      window_->nominal_refresh_hz() > 0 ? window_->nominal_refresh_hz() : kFallbackRefreshHz;
  return acquisition::ns_from_seconds(1.0 / hz);
}

std::string WindowPresenter::instructions() const {
  if (instructions_) return *instructions_;
  return options_.manual ? "Move the circle with the mouse."
                         : "Chase the circle with your fingertip.\nKeep the tip on its centre.";
}

void WindowPresenter::flip_unlogged() {
  if (capture_) last_frame_ = window_->read_back_buffer();
  window_->flip(clock_);
}

MessageKey WindowPresenter::show_message(const std::string& text) {
  MessageKey key = MessageKey::none;
  for (const InputEvent& e : window_->poll_events()) {
    if (e.kind != InputEvent::Kind::Key || !e.pressed) continue;
    if (e.key == Key::Escape) key = MessageKey::quit;
    if ((e.key == Key::Space || e.key == Key::Enter) && key == MessageKey::none) {
      key = MessageKey::advance;
    }
  }
  if (window_->close_requested()) key = MessageKey::quit;
  begin_frame(display_.width_px, display_.height_px, options_.background);
  text_.draw_centred(text, text_colour_);
  flip_unlogged();
  return key;
}

bool WindowPresenter::run_intro() {
  // The first frames of a context are slow (shader compilation in Mesa): spend them here, not on
  // the first target. Everything is drawn once, in the background colour, so the scene's states
  // are compiled, and the pause banner is rendered before any frame of the session needs it.
  const std::string intro = instructions() + "\n\n" + kIntroKeys;
  for (int k = 0; k < 3; ++k) {
    begin_frame(display_.width_px, display_.height_px, options_.background);
    fill_disc(display_.width_px / 2.0, display_.height_px / 2.0, 50.0, options_.background);
    fill_ring(display_.width_px / 2.0, display_.height_px / 2.0, 6.0, 9.0, options_.background);
    fill_rect(0, 0, 20, 20, options_.background);
    text_.draw_top(kPausedText, options_.background);
    present();
  }
  log_ = FrameLog(window_->nominal_refresh_hz());
  if (!options_.intro) return !quit_;
  const TimeNs frame_ns = this->frame_ns();
  // A manual clock does not move by itself: step it a frame per flip, as a screen would.
  auto next_frame = [&] {
    flip_unlogged();
    if (clock_.is_manual()) clock_.sleep_until(clock_.now() + frame_ns);
  };
  for (bool begin = false; !begin;) {
    for (const InputEvent& e : window_->poll_events()) {
      if (e.kind != InputEvent::Kind::Key || !e.pressed) continue;
      if (e.key == Key::Escape) quit_ = true;
      if (e.key == Key::Space || e.key == Key::Enter) begin = true;
    }
    if (quit_ || window_->close_requested() || acquisition::interrupt_requested()) return false;
    begin_frame(display_.width_px, display_.height_px, options_.background);
    text_.draw_centred(intro, text_colour_);
    next_frame();
  }
  const TimeNs countdown_end = clock_.now() + acquisition::ns_from_seconds(options_.countdown_s);
  for (TimeNs now = clock_.now(); now < countdown_end; now = clock_.now()) {
    for (const InputEvent& e : window_->poll_events()) {
      if (e.kind == InputEvent::Kind::Key && e.pressed && e.key == Key::Escape) quit_ = true;
    }
    if (quit_ || window_->close_requested() || acquisition::interrupt_requested()) return false;
    begin_frame(display_.width_px, display_.height_px, options_.background);
    const int left = static_cast<int>(std::ceil(acquisition::seconds_from_ns(countdown_end - now)));
    text_.draw_centred(std::to_string(left), text_colour_, kCountdownScale);
    next_frame();
  }
  return true;
}

void WindowPresenter::start(TimeNs session_start_ns) {
  start_ns_ = session_start_ns;
  next_ = 0;
  current_.reset();
  shown_.clear();
  taken_ = fed_ = 0;
}

void WindowPresenter::move_manual_target(double u_px, double v_px) {
  const auto m = display_.m_from_px(u_px, v_px);
  manual_pending_ =
      Shown{0, std::clamp(m[0], 0.0, display_.width_m), std::clamp(m[1], 0.0, display_.height_m)};
}

void WindowPresenter::handle_input() {
  for (const InputEvent& e : window_->poll_events()) {
    switch (e.kind) {
      case InputEvent::Kind::Key:
        if (!e.pressed) break;
        if (e.key == Key::Escape) quit_ = true;
        if (e.key == Key::Space) {
          paused_ = !paused_;
          if (paused_) {
            paused_since_ns_ = clock_.now();
          } else {
            paused_total_ns_ += clock_.now() - paused_since_ns_;
          }
        }
        break;
      case InputEvent::Kind::MouseButton:
        dragging_ = e.pressed;
        if (e.pressed && options_.manual && !paused_) move_manual_target(e.u_px, e.v_px);
        break;
      case InputEvent::Kind::CursorMove:
        if (dragging_ && options_.manual && !paused_) move_manual_target(e.u_px, e.v_px);
        break;
    }
  }
  if (window_->close_requested()) quit_ = true;
}

void WindowPresenter::update(TimeNs now) {
  handle_input();
  std::optional<Shown> next;
  if (!paused_ && options_.manual) {
    if (!current_) {
      const auto c = display_.centre_m();
      next = Shown{0, c[0], c[1]};
    }
    if (manual_pending_) next = manual_pending_;
    manual_pending_.reset();
    if (next) next->index = manual_index_++;
  } else if (!paused_) {
    const TimeNs schedule_now = now - start_ns_ - paused_total_ns_;
    while (next_ < schedule_.size() &&
           acquisition::ns_from_seconds(schedule_[next_].onset_s) <= schedule_now) {
      if (next) ++skipped_;
      const ScheduledTarget& s = schedule_[next_++];
      next = Shown{s.index, s.x_m, s.y_m};
    }
  }
  if (next) {
    current_ = next;
    ++changes_;
  }
  draw_scene();
  const FlipStamp flip = present();
  if (next) {
    const auto px = display_.px_from_m(next->x_m, next->y_m);
    shown_.push_back({next->index, flip.time_ns, flip.frame, next->x_m, next->y_m, px[0], px[1]});
  }
}

void WindowPresenter::draw_scene() {
  begin_frame(display_.width_px, display_.height_px, options_.background);
  const double px_per_m = display_.width_px / display_.width_m;
  if (current_) {
    const auto px = display_.px_from_m(current_->x_m, current_->y_m);
    fill_disc(px[0], px[1], options_.target_diameter_mm * 1e-3 / 2 * px_per_m,
              options_.target_colour);
  }
  if (options_.feedback_cursor && feedback_m_) {
    const auto px = display_.px_from_m((*feedback_m_)[0], (*feedback_m_)[1]);
    fill_ring(px[0], px[1], 6.0, 9.0, kFeedbackColour);
  }
  if (options_.photodiode) {
    const double side = std::round(options_.photodiode_mm * 1e-3 * px_per_m);
    fill_rect(0, 0, side, side, changes_ % 2 ? Rgb{255, 255, 255} : Rgb{0, 0, 0});
  }
  if (paused_) text_.draw_top(kPausedText, text_colour_);
}

FlipStamp WindowPresenter::present() {
  if (capture_) last_frame_ = window_->read_back_buffer();
  // A display that reports no refresh rate (Xvfb) has no vsync to wait for: pace the frames at
  // the fallback rate so the loop does not spin, leaving the last swap's time for this one.
  // Manual clocks are stepped by their owner.
  if (window_->nominal_refresh_hz() <= 0 && !clock_.is_manual() && !log_.flips().empty()) {
    clock_.sleep_until(log_.flips().back().time_ns + frame_ns() - last_swap_ns_);
  }
  const TimeNs before = clock_.now();
  const FlipStamp flip = window_->flip(clock_);
  last_swap_ns_ = clock_.now() - before;
  log_.add(flip);
  return flip;
}

std::vector<Onset> WindowPresenter::take_onsets() {
  std::vector<Onset> out(shown_.begin() + static_cast<std::ptrdiff_t>(taken_), shown_.end());
  taken_ = shown_.size();
  return out;
}

void WindowPresenter::targets_shown_until(TimeNs t, std::vector<acquisition::ShownTarget>& out) {
  for (; fed_ < shown_.size() && shown_[fed_].time_ns <= t; ++fed_) {
    out.push_back({shown_[fed_].index, shown_[fed_].time_ns, {shown_[fed_].x_m, shown_[fed_].y_m}});
  }
}

std::optional<double> WindowPresenter::refresh_rate_hz() const {
  const double measured = log_.measured_refresh_hz();
  if (measured > 0) return measured;
  if (window_->nominal_refresh_hz() > 0) return window_->nominal_refresh_hz();
  return std::nullopt;
}

nlohmann::json WindowPresenter::session_facts() const {
  const nlohmann::json s = log_.summary();
  const TimeNs paused_ns =
      paused_total_ns_ + (paused_ ? clock_.now() - paused_since_ns_ : TimeNs{0});
  return {{"Presenter", "window"},
          {"Fullscreen", window_->fullscreen()},
          {"FlipTimestamps", window_->has_oml_sync() && !clock_.is_manual()
                                 ? "GLX_OML_sync_control vblank"
                                 : "after swap and glFinish"},
          {"FramePacing", clock_.is_manual() ? "stepped by a manual clock"
                          : window_->nominal_refresh_hz() > 0
                              ? "vsync"
                              : "software at 60 Hz: the display reports no refresh rate"},
          {"StimulusFrames", s["Frames"]},
          {"StimulusDroppedFrames", s["DroppedFrames"]},
          {"StimulusLongFrameIntervals", s["LongIntervals"]},
          {"StimulusRefreshRate_Hz", s["RefreshRate_Hz"]},
          {"StimulusNominalRefreshRate_Hz", s["NominalRefreshRate_Hz"]},
          {"StimulusFrameInterval_ms", s["FrameInterval_ms"]},
          {"SkippedTargets", skipped_},
          {"Paused_s", acquisition::seconds_from_ns(paused_ns)},
          {"ScheduleMode", options_.manual ? "manual" : "random"},
          {"Target",
           {{"Diameter_mm", options_.target_diameter_mm},
            {"Colour", colour_text(options_.target_colour)},
            {"Background", colour_text(options_.background)}}},
          {"Text",
           {{"CapHeight_mm", options_.text_mm},
            {"CapHeight_px", text_.cap_height_px()},
            {"Font", text_.font_file()}}},
          {"Photodiode",
           options_.photodiode ? nlohmann::json(options_.photodiode_mm) : nlohmann::json("off")}};
}

}  // namespace chaserig::stimulus
