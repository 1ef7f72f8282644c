// The pipeline's stages and its two ways of running them (an acquisition thread, or inline on a
// manual clock). Reconnects happen here, once, for every device and presenter.
#include "acquisition/pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

namespace chaserig::acquisition {

Pipeline::Pipeline(Source& source, Clock& clock, PipelineOptions options)
    : source_(source),
      clock_(clock),
      options_(std::move(options)),
      guard_(options_.guard),
      reconnects_left_(options_.max_reconnects) {}

Pipeline::~Pipeline() { stop(); }

void Pipeline::start() {
  origin_ns_ = options_.origin_ns.value_or(clock_.now());
  source_.start(origin_ns_);
  started_ = true;
  if (options_.threaded) thread_ = std::thread([this] { run_thread(); });
}

PipelineState Pipeline::after_failed_read(ReadStatus status) {
  if (status == ReadStatus::EndOfStream) {
    std::lock_guard lock(mutex_);
    end_reason_ = "end of stream";
    return PipelineState::Ended;
  }
  {
    std::lock_guard lock(mutex_);
    guard_.note_disconnect();
  }
  const std::string why = source_.error();
  std::cerr << "chaserig: warning: device error: " << why << "\n";
  if (source_.await_return(0) != DeviceReturn::NotExpected) {
    std::lock_guard lock(mutex_);
    absent_since_ = clock_.now();
    std::cerr << "chaserig: warning: the device left; the session goes on, and the device is "
                 "reopened when it returns\n";
    return PipelineState::Running;
  }
  while (reconnects_left_-- > 0) {
    try {
      source_.stop();
      source_.start(origin_ns_);
      std::lock_guard lock(mutex_);
      guard_.note_reconnect();
      std::cerr << "chaserig: warning: device reopened\n";
      return PipelineState::Running;
    } catch (const std::exception& e) {
      std::cerr << "chaserig: warning: reopening failed: " << e.what() << "\n";
    }
  }
  std::lock_guard lock(mutex_);
  end_reason_ = "device error: " + why;
  return PipelineState::Failed;
}

PipelineState Pipeline::while_absent(TimeNs timeout_ns) {
  if (source_.await_return(timeout_ns) != DeviceReturn::Back) return PipelineState::Running;
  const TimeNs attempt = clock_.now();
  if (attempt < retry_at_) {  // a reopen failed just now: the next try waits its turn
    clock_.sleep_until(std::min(retry_at_, attempt + timeout_ns));
    return PipelineState::Running;
  }
  try {
    source_.stop();
    source_.start(origin_ns_);
  } catch (const std::exception& e) {
    // Back but not openable yet (permissions being applied, still enumerating): try again each
    // second, saying so once per reason.
    retry_at_ = attempt + kNsPerSecond;
    if (e.what() != last_reopen_error_) {
      last_reopen_error_ = e.what();
      std::cerr << "chaserig: warning: the device is back but did not open: " << e.what()
                << " (trying again each second)\n";
    }
    return PipelineState::Running;
  }
  last_reopen_error_.clear();
  const TimeNs now = clock_.now();
  const DeviceAbsence gap{seconds_from_ns(*absent_since_ - origin_ns_),
                          seconds_from_ns(now - origin_ns_)};
  std::lock_guard lock(mutex_);
  absent_since_.reset();
  guard_.note_reconnect();
  absences_.push_back(gap);
  std::cerr << "chaserig: warning: device back and reopened after " << gap.to_s - gap.from_s
            << " s away\n";
  return PipelineState::Running;
}

PipelineState Pipeline::step(TimeNs timeout_ns, std::vector<Delivered>* direct) {
  if (absent_since_) return while_absent(timeout_ns);
  Sample s;
  // The read runs unlocked: it is the device's own wait. Everything after it is under the lock,
  // which costs nothing inline and lets faults() read a consistent snapshot while threaded.
  const ReadStatus st = source_.read(s, timeout_ns);
  if (st == ReadStatus::Timeout) {
    std::lock_guard lock(mutex_);
    guard_.note_silence(clock_.now());
    return PipelineState::Running;
  }
  if (st != ReadStatus::Ok) return after_failed_read(st);
  std::lock_guard lock(mutex_);
  if (!guard_.admit(s)) return PipelineState::Running;
  if (options_.to_screen) {
    s.capture_position_m = s.position_m;
    if (s.valid) s.position_m = options_.to_screen->point(s.position_m);
    if (s.orientation) s.orientation = options_.to_screen->orientation(*s.orientation);
  }
  if (direct) {
    direct->push_back({std::move(s), guard_.dropped_before_last()});
    return PipelineState::Running;
  }
  Delivered d{std::move(s), guard_.dropped_before_last()};
  if (queue_.size() >= options_.queue_capacity) {
    ++queue_overflow_;
    ++overflow_pending_;
  } else {
    d.dropped_before += overflow_pending_;
    overflow_pending_ = 0;
    queue_.push_back(std::move(d));
    arrived_.notify_one();
  }
  return PipelineState::Running;
}

void Pipeline::run_thread() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stop_requested_) return;
    }
    const PipelineState st = step(options_.read_timeout_ns, nullptr);
    if (st != PipelineState::Running) {
      std::lock_guard lock(mutex_);
      state_ = st;
      arrived_.notify_one();
      return;
    }
  }
}

PipelineState Pipeline::poll(std::vector<Delivered>& out, TimeNs wait_ns) {
  if (!options_.threaded) {
    if (state_ != PipelineState::Running) return state_;
    state_ = step(wait_ns, &out);
    return state_;
  }
  std::unique_lock lock(mutex_);
  if (queue_.empty() && state_ == PipelineState::Running && wait_ns > 0) {
    arrived_.wait_for(lock, std::chrono::nanoseconds(wait_ns),
                      [&] { return !queue_.empty() || state_ != PipelineState::Running; });
  }
  const bool had = !queue_.empty();
  while (!queue_.empty()) {
    out.push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
  return had ? PipelineState::Running : state_;
}

void Pipeline::stop() {
  if (stopped_) return;
  stopped_ = true;
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  if (thread_.joinable()) thread_.join();
  if (started_) source_.stop();
}

std::string Pipeline::end_reason() const {
  std::lock_guard lock(mutex_);
  return end_reason_;
}

DeviceFaults Pipeline::faults() const {
  std::lock_guard lock(mutex_);
  DeviceFaults f = guard_.faults();
  f.queue_overflow = queue_overflow_;
  f.absences = absences_;
  if (absent_since_) {  // still away: the absence lasts to now (the session's end, at close)
    f.absences.push_back(
        {seconds_from_ns(*absent_since_ - origin_ns_), seconds_from_ns(clock_.now() - origin_ns_)});
  }
  return f;
}

}  // namespace chaserig::acquisition
