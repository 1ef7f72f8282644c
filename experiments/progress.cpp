// The progress reporter: when to redraw (throttled by the injected clock), the bar and the plain
// line, and the time left from the mean time per item so far.
#include "experiments/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace chaserig::experiments {

namespace {

// "m:ss", or "h:mm:ss" from an hour on.
std::string minutes_seconds(double s) {
  const long total = std::lround(std::max(0.0, s));
  const auto two_digits = [](std::string& out, long v) {
    if (v < 10) out += '0';
    out += std::to_string(v);
  };
  std::string out;
  if (total >= 3600) {
    out = std::to_string(total / 3600);
    out += ':';
    two_digits(out, total / 60 % 60);
  } else {
    out = std::to_string(total / 60);
  }
  out += ':';
  two_digits(out, total % 60);
  return out;
}

int stderr_columns() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

}  // namespace

Progress::Progress(std::string what, std::string unit, std::ostream& out, ProgressOptions options)
    : what_(std::move(what)), unit_(std::move(unit)), out_(out), options_(std::move(options)) {}

Progress Progress::on_stderr(std::string what, std::string unit) {
  ProgressOptions options;
  options.terminal = ::isatty(STDERR_FILENO) == 1;
  if (options.terminal) options.width = stderr_columns();
  return Progress(std::move(what), std::move(unit), std::cerr, std::move(options));
}

Progress::~Progress() { finish(); }

void Progress::start(std::size_t total) {
  const std::lock_guard lock(mutex_);
  total_ = total;
  done_ = 0;
  started_ = true;
  finished_ = false;
  start_s_ = options_.clock_s();
  last_tenth_ = 0;
  drawn_done_ = static_cast<std::size_t>(-1);
  draw_locked(true);
}

void Progress::advance(std::size_t n) {
  const std::lock_guard lock(mutex_);
  if (!started_ || finished_) return;
  done_ = std::min(total_, done_ + n);
  draw_locked(done_ == total_);
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  if (!started_ || finished_) return;
  if (drawn_done_ != done_) draw_locked(true);
  if (options_.terminal) out_ << '\n';
  out_.flush();
  finished_ = true;
}

std::string Progress::time_left_locked(double now) const {
  if (done_ == total_) {
    std::string took = "done in ";
    took += minutes_seconds(now - start_s_);
    return took;
  }
  if (done_ == 0) return "--:-- left";
  const double per_item = (now - start_s_) / static_cast<double>(done_);
  return minutes_seconds(per_item * static_cast<double>(total_ - done_)) + " left";
}

void Progress::draw_locked(bool force) {
  const double now = options_.clock_s();
  const std::size_t tenth = total_ == 0 ? 10 : done_ * 10 / total_;
  if (!force) {
    if (options_.terminal && now - last_draw_s_ < options_.redraw_every_s) return;
    if (!options_.terminal && tenth == last_tenth_ && now - last_draw_s_ < options_.line_every_s)
      return;
  }
  last_draw_s_ = now;
  last_tenth_ = tenth;
  drawn_done_ = done_;
  const int percent = total_ == 0 ? 100 : static_cast<int>(done_ * 100 / total_);
  std::string counts = std::to_string(done_);
  counts += '/';
  counts += std::to_string(total_);
  counts += ' ';
  counts += unit_;
  const std::string left = time_left_locked(now);
  if (!options_.terminal) {
    out_ << what_ << ": " << counts << " (" << percent << "%), " << left << '\n';
    out_.flush();
    return;
  }
  std::string tail = "  ";
  tail += counts;
  tail += "  ";
  tail += std::to_string(percent);
  tail += "%  ";
  tail += left;
  const int fixed = static_cast<int>(what_.size() + tail.size()) + 4;  // "  [" and "]"
  const int bar = std::clamp(options_.width - 1 - fixed, 10, 40);
  const int filled = total_ == 0 ? bar : static_cast<int>(done_ * bar / total_);
  std::string line = "\r";
  line += what_;
  line += "  [";
  line.append(static_cast<std::size_t>(filled), '#');
  line.append(static_cast<std::size_t>(bar - filled), '.');
  line += ']';
  line += tail;
  // Clear what a longer previous line left (time left shrinks as work goes on).
  line += "\033[K";
  out_ << line;
  out_.flush();
}

}  // namespace chaserig::experiments
