// GLFW is initialised once per open window (reference-counted) and its error callback keeps the
// last message, so every failure reaches the user with GLFW's own reason.
#include "stimulus/gl_window.hpp"

#include <GL/glx.h>
#include <GLFW/glfw3.h>
#include <time.h>

#include <cstring>
#include <string>

namespace chaserig::stimulus {

namespace {

std::string g_last_error;
int g_glfw_users = 0;

extern "C" void remember_glfw_error(int, const char* description) {
  g_last_error = description ? description : "unknown GLFW error";
}

void acquire_glfw() {
  if (g_glfw_users == 0) {
    glfwSetErrorCallback(remember_glfw_error);
    g_last_error.clear();
    if (glfwInit() != GLFW_TRUE) {
      const char* display = std::getenv("DISPLAY");
      throw DisplayUnavailable(
          "no display for the stimulus window (" + g_last_error + "; DISPLAY is " +
              (display && *display ? std::string("'") + display + "'" : std::string("not set")) +
              ")",
          "; run with --presenter headless to record without a window");
    }
  }
  ++g_glfw_users;
}

void release_glfw() {
  if (--g_glfw_users == 0) glfwTerminate();
}

TimeNs monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * acquisition::kNsPerSecond + ts.tv_nsec;
}

GLFWmonitor* pick_monitor(int index) {
  int n = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&n);
  if (index < 0 || index >= n) {
    throw std::invalid_argument("--monitor " + std::to_string(index) + ": " + std::to_string(n) +
                                " monitor(s) connected, so the index must " + "be in 0.." +
                                std::to_string(n - 1));
  }
  return monitors[index];
}

}  // namespace

int GlWindow::monitor_count() {
  acquire_glfw();
  int n = 0;
  glfwGetMonitors(&n);
  release_glfw();
  return n;
}

GlWindow::GlWindow(const WindowOptions& o) {
  acquire_glfw();
  try {
    GLFWmonitor* monitor = pick_monitor(o.monitor.value_or(0));
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    if (!mode) throw DisplayUnavailable("the monitor reports no video mode (" + g_last_error + ")");
    monitor_width_px_ = mode->width;
    monitor_height_px_ = mode->height;
    refresh_hz_ = mode->refreshRate;
    glfwGetMonitorPhysicalSize(monitor, &monitor_width_mm_, &monitor_height_mm_);
    fullscreen_ = o.monitor.has_value();
    int w = o.width_px, h = o.height_px;
    if (fullscreen_) {
      w = mode->width;
      h = mode->height;
      glfwWindowHint(GLFW_RED_BITS, mode->redBits);
      glfwWindowHint(GLFW_GREEN_BITS, mode->greenBits);
      glfwWindowHint(GLFW_BLUE_BITS, mode->blueBits);
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    } else if (w < 1 || h < 1 || w > mode->width || h > mode->height) {
      throw std::invalid_argument("a " + std::to_string(w) + " x " + std::to_string(h) +
                                  " px window does not fit the " + std::to_string(mode->width) +
                                  " x " + std::to_string(mode->height) + " px monitor");
    }
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // no multisampling: drawn edges are where the maths says
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    window_ = glfwCreateWindow(w, h, o.title.c_str(), fullscreen_ ? monitor : nullptr, nullptr);
    if (!window_)
      throw DisplayUnavailable("cannot open the stimulus window (" + g_last_error + ")");
  } catch (...) {
    release_glfw();
    throw;
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, on_key);
  glfwSetMouseButtonCallback(window_, on_button);
  glfwSetCursorPosCallback(window_, on_cursor);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(o.vsync ? 1 : 0);
  glfwGetFramebufferSize(window_, &width_px_, &height_px_);
  const char* extensions =
      glXQueryExtensionsString(glXGetCurrentDisplay(), DefaultScreen(glXGetCurrentDisplay()));
  if (extensions && std::strstr(extensions, "GLX_OML_sync_control")) {
    oml_ = reinterpret_cast<OmlFn>(
        glXGetProcAddress(reinterpret_cast<const GLubyte*>("glXGetSyncValuesOML")));
  }
}

GlWindow::~GlWindow() {
  glfwDestroyWindow(window_);
  release_glfw();
}

void GlWindow::on_key(GLFWwindow* w, int key, int, int action, int) {
  auto* self = static_cast<GlWindow*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_REPEAT) return;
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = key == GLFW_KEY_ESCAPE                              ? Key::Escape
          : key == GLFW_KEY_SPACE                             ? Key::Space
          : key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER ? Key::Enter
                                                              : Key::Other;
  e.pressed = action == GLFW_PRESS;
  self->received_.push_back(e);
}

void GlWindow::on_button(GLFWwindow* w, int button, int action, int) {
  auto* self = static_cast<GlWindow*>(glfwGetWindowUserPointer(w));
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  InputEvent e;
  e.kind = InputEvent::Kind::MouseButton;
  e.pressed = action == GLFW_PRESS;
  e.u_px = self->cursor_u_;
  e.v_px = self->cursor_v_;
  self->received_.push_back(e);
}

void GlWindow::on_cursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<GlWindow*>(glfwGetWindowUserPointer(w));
  self->cursor_u_ = x;
  self->cursor_v_ = y;
  InputEvent e;
  e.kind = InputEvent::Kind::CursorMove;
  e.u_px = x;
  e.v_px = y;
  self->received_.push_back(e);
}

std::vector<InputEvent> GlWindow::poll_events() {
  glfwPollEvents();
  std::vector<InputEvent> out(received_.begin(), received_.end());
  out.insert(out.end(), injected_.begin(), injected_.end());
  received_.clear();
  injected_.clear();
  return out;
}

bool GlWindow::close_requested() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void GlWindow::make_current() { glfwMakeContextCurrent(window_); }

RgbImage GlWindow::read_back_buffer() const {
  RgbImage im;
  im.width = width_px_;
  im.height = height_px_;
  im.pixels.resize(static_cast<std::size_t>(width_px_) * height_px_ * 3);
  std::vector<std::uint8_t> rows(im.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width_px_, height_px_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL rows start at the bottom; images here start at the top.
  const std::size_t stride = static_cast<std::size_t>(width_px_) * 3;
  for (int v = 0; v < height_px_; ++v) {
    std::memcpy(&im.pixels[static_cast<std::size_t>(v) * stride],
                &rows[static_cast<std::size_t>(height_px_ - 1 - v) * stride], stride);
  }
  return im;
}

FlipStamp GlWindow::flip(acquisition::Clock& clock) {
  glfwSwapBuffers(window_);
  glFinish();  // returns once the swap has been executed, so "now" is the flip, not the request
  FlipStamp stamp;
  stamp.time_ns = clock.now();
  stamp.frame = frames_++;
  std::int64_t ust_us = 0, msc = 0, sbc = 0;
  if (oml_ && !clock.is_manual() &&
      oml_(glXGetCurrentDisplay(), glXGetCurrentDrawable(), &ust_us, &msc, &sbc)) {
    // UST is CLOCK_MONOTONIC in microseconds on Mesa's DRI drivers; shift it onto the rig clock.
    stamp.time_ns = ust_us * 1000 + (clock.now() - monotonic_ns());
    if (!first_msc_) first_msc_ = msc;
    stamp.frame = msc - *first_msc_;
  }
  return stamp;
}

}  // namespace chaserig::stimulus
