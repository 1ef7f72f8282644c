// The window presenter: draws the schedule's target in a GLFW window, stamps each change at the
// flip that showed it, logs every frame, and takes the operator's Esc, Space and mouse.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "acquisition/clock.hpp"
#include "stimulus/colour.hpp"
#include "stimulus/frame_log.hpp"
#include "stimulus/gl_window.hpp"
#include "stimulus/presenter.hpp"
#include "stimulus/screen_text.hpp"

namespace chaserig::stimulus {

struct WindowPresenterOptions {
  double target_diameter_mm = 30.0;
  Rgb target_colour{255, 255, 255};
  Rgb background{0, 0, 0};
  // A square in the top-left corner that turns from black to white (or back) with every target
  // change, for a photodiode taped over it.
  bool photodiode = false;
  double photodiode_mm = 20.0;
  // The paper's user-controlled mode: no schedule; a click or drag puts the target there.
  bool manual = false;
  bool intro = true;  // instruction screen (until Space) and countdown
  double countdown_s = 3.0;
  bool feedback_cursor = false;  // a ring at the tracked fingertip
  // The height of a capital letter in the instructions and messages, on the glass: 10 mm reads
  // easily at arm's length and is still legible from 3 m.
  double text_mm = 10.0;
};

class WindowPresenter final : public Presenter {
 public:
  // `clock` is the rig clock (steady for a live run, manual in tests, which then advance it).
  // Throws std::runtime_error when no font can be found for the text.
  WindowPresenter(std::unique_ptr<GlWindow> window, calibration::DisplayGeometry display,
                  std::vector<ScheduledTarget> schedule, WindowPresenterOptions options,
                  acquisition::Clock& clock);

  void set_instructions(const std::string& text) override { instructions_ = text; }
  bool has_screen() const override { return true; }
  MessageKey show_message(const std::string& text) override;
  bool run_intro() override;
  void start(TimeNs session_start_ns) override;
  void update(TimeNs now) override;
  std::vector<Onset> take_onsets() override;
  void targets_shown_until(TimeNs t, std::vector<acquisition::ShownTarget>& out) override;
  bool quit_requested() const override { return quit_; }
  bool paces_loop() const override { return true; }
  void show_feedback(std::optional<std::array<double, 2>> fingertip_m) override {
    feedback_m_ = fingertip_m;
  }
  nlohmann::json session_facts() const override;
  std::optional<double> refresh_rate_hz() const override;

  bool paused() const { return paused_; }
  const FrameLog& frame_log() const { return log_; }
  const calibration::DisplayGeometry& display() const { return display_; }
  GlWindow& window() { return *window_; }
  // Hands the window on (a study keeps one open from block to block, so the subject never sees
  // the desktop between them); the presenter must not be used after.
  std::unique_ptr<GlWindow> release_window() { return std::move(window_); }
  // Tests: keep the back buffer of the last frame drawn, read just before its flip.
  void capture_frames(bool on) { capture_ = on; }
  const RgbImage& last_frame() const { return last_frame_; }

 private:
  struct Shown {
    int index;
    double x_m, y_m;
  };
  void handle_input();
  void move_manual_target(double u_px, double v_px);
  void draw_scene();
  FlipStamp present();
  // A frame outside the session (intro, messages): flipped, not logged.
  void flip_unlogged();
  std::string instructions() const;
  TimeNs frame_ns() const;  // the nominal frame period, or the fallback's

  std::unique_ptr<GlWindow> window_;
  ScreenText text_;  // after the window: its textures go while the context is still there
  Rgb text_colour_;
  std::optional<std::string> instructions_;
  calibration::DisplayGeometry display_;
  std::vector<ScheduledTarget> schedule_;
  WindowPresenterOptions options_;
  acquisition::Clock& clock_;
  FrameLog log_;
  TimeNs start_ns_ = 0;
  TimeNs paused_total_ns_ = 0;
  TimeNs paused_since_ns_ = 0;
  TimeNs last_swap_ns_ = 0;  // how long the last swap and glFinish took
  bool paused_ = false, quit_ = false, dragging_ = false;
  std::size_t next_ = 0;                 // next scheduled target
  std::optional<Shown> current_;         // on screen now
  std::optional<Shown> manual_pending_;  // where the operator put the target this frame
  int manual_index_ = 0;
  int changes_ = 0;           // target changes so far: the photodiode patch's colour
  std::int64_t skipped_ = 0;  // scheduled targets replaced before any frame showed them
  std::optional<std::array<double, 2>> feedback_m_;
  std::vector<Onset> shown_;
  std::size_t taken_ = 0, fed_ = 0;
  bool capture_ = false;
  RgbImage last_frame_;
};

}  // namespace chaserig::stimulus
