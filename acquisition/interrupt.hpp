// The operator's Ctrl-C (SIGINT) or a supervisor's SIGTERM, as one process-wide flag that every
// wait checks (intro, countdown, device start-up, calibration targets, the recording loop).
#pragma once

namespace chaserig::acquisition {

// True once SIGINT or SIGTERM arrived while an InterruptScope was alive.
bool interrupt_requested();

// Installs the handlers for its lifetime (clearing the flag first) and restores the old ones.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

}  // namespace chaserig::acquisition
