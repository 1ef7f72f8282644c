// The presenter interface: it shows the schedule on the rig clock and stamps each target change
// at the frame that showed it. It is also the TargetFeed a simulated subject watches.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/target_feed.hpp"
#include "calibration/display_geometry.hpp"
#include "stimulus/schedule.hpp"

namespace chaserig::stimulus {

using acquisition::TimeNs;

struct Onset {
  int index = 0;
  TimeNs time_ns = 0;                 // rig clock of the flip (headless: the scheduled time)
  std::optional<std::int64_t> frame;  // presenter frame counter, where there are frames
  double x_m = 0.0, y_m = 0.0;
  double px_x = 0.0, px_y = 0.0;
};

// A key the subject or operator pressed on a message screen.
enum class MessageKey { none, advance /* Space or Enter */, quit /* Esc */ };

class Presenter : public acquisition::TargetFeed {
 public:
  // The instruction text run_intro() shows (a protocol sets it per block).
  virtual void set_instructions(const std::string& /*text*/) {}
  // Whether there is a screen the subject sees and can press keys in (a window).
  virtual bool has_screen() const { return false; }
  // A message screen between blocks (a break, the end): shows `text` centred, pumps the window's
  // events and returns the key pressed since the last call. Called every few tens of
  // milliseconds while the message is up; without a screen it shows nothing.
  virtual MessageKey show_message(const std::string& /*text*/) { return MessageKey::none; }
  // Before the session clock starts: an instruction screen and countdown where there is a
  // screen. False when the operator ended the session there.
  virtual bool run_intro() { return true; }
  virtual void start(TimeNs session_start_ns) = 0;
  // Shows what is due at `now` (a window also draws and flips). Cheap when nothing changes.
  virtual void update(TimeNs now) = 0;
  // Onsets stamped since the last call, in order.
  virtual std::vector<Onset> take_onsets() = 0;
  // The operator asked to end the session (Esc in a window).
  virtual bool quit_requested() const { return false; }
  virtual void stop() {}
  // True when update() waits for the display's next frame, so the experiment loop runs once per
  // frame and drains the source without blocking; false when the source sets the pace.
  virtual bool paces_loop() const { return false; }
  // The tracked fingertip in the screen frame (nullopt: not tracked now), for a feedback cursor.
  virtual void show_feedback(std::optional<std::array<double, 2>> /*fingertip_m*/) {}
  // Facts for the session's "ChaseRig" object (frames, drops...) and the measured refresh rate.
  virtual nlohmann::json session_facts() const { return nlohmann::json::object(); }
  virtual std::optional<double> refresh_rate_hz() const { return std::nullopt; }
};

}  // namespace chaserig::stimulus
