// The stimulus window: GLFW + OpenGL, fullscreen on a chosen monitor or windowed, vsync on, flip
// stamps on the rig clock, and an input queue that tests fill with injected events.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "acquisition/clock.hpp"
#include "stimulus/image.hpp"

struct GLFWwindow;

namespace chaserig::stimulus {

using acquisition::TimeNs;

// No display to open a window on (DISPLAY unset, X server gone). The message is the reason and
// a hint (`--presenter headless` works); a command without that option words its own hint.
class DisplayUnavailable : public std::runtime_error {
 public:
  explicit DisplayUnavailable(const std::string& reason, const std::string& hint = "")
      : std::runtime_error(reason + hint), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

struct WindowOptions {
  std::optional<int> monitor;  // fullscreen on this monitor (0 = primary); unset: windowed
  int width_px = 1280, height_px = 720;  // windowed size
  bool vsync = true;
  std::string title = "ChaseRig";
};

enum class Key { Escape, Space, Enter, Other };

// Window input in window pixels (origin top-left, v down). Mouse buttons are the left button.
struct InputEvent {
  enum class Kind { Key, MouseButton, CursorMove };
  Kind kind = Kind::Key;
  Key key = Key::Other;
  bool pressed = true;  // Key and MouseButton: press (true) or release
  double u_px = 0.0, v_px = 0.0;
};

// One flip: the rig-clock time the frame became visible and its frame counter.
struct FlipStamp {
  TimeNs time_ns = 0;
  std::int64_t frame = 0;
};

class GlWindow {
 public:
  // Throws DisplayUnavailable when no window can be opened at all, std::invalid_argument for a
  // monitor index out of range or a windowed size larger than the monitor.
  explicit GlWindow(const WindowOptions& options);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  int width_px() const { return width_px_; }  // the drawable area
  int height_px() const { return height_px_; }
  // The monitor the window is on: its mode in pixels and physical size from EDID (0 if unknown).
  int monitor_width_px() const { return monitor_width_px_; }
  int monitor_height_px() const { return monitor_height_px_; }
  int monitor_width_mm() const { return monitor_width_mm_; }
  int monitor_height_mm() const { return monitor_height_mm_; }
  double nominal_refresh_hz() const { return refresh_hz_; }  // 0 when the mode does not say
  bool fullscreen() const { return fullscreen_; }
  // Flip stamps come from GLX_OML_sync_control (the vblank's time and counter) when the driver
  // has it and the rig clock is real; otherwise the clock right after swap and glFinish.
  bool has_oml_sync() const { return oml_ != nullptr; }

  // Window events since the last call (GLFW callbacks, then injected ones), in order.
  std::vector<InputEvent> poll_events();
  void inject(const InputEvent& event) { injected_.push_back(event); }
  bool close_requested() const;  // the window manager's close button

  // Makes the context current (drawing happens between flips).
  void make_current();
  // The back buffer as drawn so far (call before flip), for tests and captures.
  RgbImage read_back_buffer() const;
  FlipStamp flip(acquisition::Clock& clock);

  static int monitor_count();  // throws DisplayUnavailable

 private:
  using OmlFn = int (*)(void*, unsigned long, std::int64_t*, std::int64_t*, std::int64_t*);
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);

  GLFWwindow* window_ = nullptr;
  int width_px_ = 0, height_px_ = 0;
  int monitor_width_px_ = 0, monitor_height_px_ = 0;
  int monitor_width_mm_ = 0, monitor_height_mm_ = 0;
  double refresh_hz_ = 0.0;
  bool fullscreen_ = false;
  OmlFn oml_ = nullptr;
  std::int64_t frames_ = 0;
  std::optional<std::int64_t> first_msc_;
  std::deque<InputEvent> received_, injected_;
  double cursor_u_ = 0.0, cursor_v_ = 0.0;
};

}  // namespace chaserig::stimulus
