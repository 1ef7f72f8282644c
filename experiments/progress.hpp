// Progress of long work (fitting many sessions, a dataset's report, generating sessions): a bar
// with counts and time left redrawn in place on a terminal, plain lines when the output is not one.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace chaserig::experiments {

struct ProgressOptions {
  bool terminal = false;  // redraw one line with '\r'; else print plain lines
  int width = 80;         // the terminal's columns
  // Seconds on any monotonic clock; injected so tests need no sleeps.
  std::function<double()> clock_s = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  double redraw_every_s = 0.1;  // terminal: at most this often (and always at the end)
  double line_every_s = 10.0;   // plain lines: at least this apart, unless a tenth is crossed
};

// Thread-safe: workers may call advance() concurrently. Nothing is printed until start().
//   terminal:  "fit  [########............]  12/40 sessions  30%  0:14 left"
//   plain:     "fit: 12/40 sessions (30%), 0:14 left"
class Progress {
 public:
  Progress(std::string what, std::string unit, std::ostream& out, ProgressOptions options = {});
  // On stderr, a terminal when stderr is one (its width from the terminal), so stdout stays
  // parseable.
  static Progress on_stderr(std::string what, std::string unit);

  void start(std::size_t total);
  void advance(std::size_t n = 1);
  // Ends the terminal line (the bar as it stands) or prints the last plain line; idempotent.
  void finish();
  ~Progress();

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  Progress(Progress&&) = delete;

 private:
  void draw_locked(bool force);
  std::string time_left_locked(double now) const;

  std::string what_, unit_;
  std::ostream& out_;
  ProgressOptions options_;
  std::mutex mutex_;
  std::size_t total_ = 0, done_ = 0;
  bool started_ = false, finished_ = false;
  double start_s_ = 0.0, last_draw_s_ = 0.0;
  std::size_t last_tenth_ = 0;
  std::size_t drawn_done_ = 0;  // the count the last line showed
};

}  // namespace chaserig::experiments
