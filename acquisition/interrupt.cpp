// The interrupt flag: a lock-free atomic, the only thing a signal handler may safely touch.
#include "acquisition/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace chaserig::acquisition {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_stop_signal(int) { g_interrupted.store(true); }

}  // namespace

bool interrupt_requested() { return g_interrupted.load(); }

InterruptScope::InterruptScope() {
  g_interrupted.store(false);
  old_int_ = std::signal(SIGINT, on_stop_signal);
  old_term_ = std::signal(SIGTERM, on_stop_signal);
}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

}  // namespace chaserig::acquisition
