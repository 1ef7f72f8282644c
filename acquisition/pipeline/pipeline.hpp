// The one acquisition pipeline every run and presenter uses: source -> guard -> mapping into the
// screen frame -> bounded queue -> the recording loop, with one reconnect policy.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "acquisition/clock.hpp"
#include "acquisition/frame_mapping.hpp"
#include "acquisition/sample_guard.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition {

struct PipelineOptions {
  // Live runs read on an acquisition thread of their own, so a frame loop never delays or
  // re-times a sample and a slow disk never stalls the device. A run on a manual clock (a
  // simulation or replay as fast as it goes) steps the same stages inline: its time is the
  // samples' own, and one thread keeps it deterministic.
  bool threaded = true;
  // Samples held between the device and the writer: 65536 is 4.5 min at 240 Hz, 33 s at 2 kHz.
  // Beyond it new samples are dropped and counted (DeviceFaults::queue_overflow).
  std::size_t queue_capacity = 65536;
  std::optional<FrameMapping> to_screen;  // a calibration; the raw position is kept
  int max_reconnects = 3;                 // reopen attempts after a device error
  // The session start, from which a device's absences are timed (default: the pipeline's start).
  std::optional<TimeNs> origin_ns;
  TimeNs read_timeout_ns = 50'000'000;  // how long one read may wait (stop stays prompt)
  SampleGuardOptions guard;
};

// A sample handed to the recording loop, with the samples lost just before it (sequence gaps
// and queue overflow), so the writer's counts stay exact.
struct Delivered {
  Sample sample;
  std::uint64_t dropped_before = 0;
};

enum class PipelineState {
  Running,
  Ended,   // the stream ended (a replay's last sample, a device that said so)
  Failed,  // the device failed and could not be reopened
};

class Pipeline {
 public:
  Pipeline(Source& source, Clock& clock, PipelineOptions options);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Starts the source (throws what it throws) and, when threaded, the acquisition thread.
  void start();
  // Appends what has arrived to `out`, waiting up to `wait_ns` for the first sample (inline: one
  // read of the source with that timeout). Samples already queued are delivered even after the
  // stream ended; the state says Ended or Failed only once the queue is empty.
  PipelineState poll(std::vector<Delivered>& out, TimeNs wait_ns);
  // Ends the thread and stops the source; idempotent.
  void stop();

  std::string end_reason() const;  // why the state is Ended or Failed
  DeviceFaults faults() const;     // a snapshot, safe while running

 private:
  void run_thread();
  // One read through guard and mapping; an admitted sample goes to `direct` (inline) or the queue.
  PipelineState step(TimeNs timeout_ns, std::vector<Delivered>* direct);
  PipelineState after_failed_read(ReadStatus status);
  // While an unplugged device is away: waits for its return, reopens it, closes the absence.
  PipelineState while_absent(TimeNs timeout_ns);

  Source& source_;
  Clock& clock_;
  PipelineOptions options_;
  SampleGuard guard_;
  int reconnects_left_;
  TimeNs origin_ns_ = 0;
  TimeNs retry_at_ = 0;            // while absent: when a failed reopen may be tried again
  std::string last_reopen_error_;  // warned about once

  mutable std::mutex mutex_;  // guards everything below, and guard_ while threaded
  std::condition_variable arrived_;
  std::deque<Delivered> queue_;
  std::uint64_t overflow_pending_ = 0;  // dropped since the last queued sample
  std::uint64_t queue_overflow_ = 0;
  std::vector<DeviceAbsence> absences_;
  std::optional<TimeNs> absent_since_;  // an unplugged device is away
  PipelineState state_ = PipelineState::Running;
  std::string end_reason_;
  bool stop_requested_ = false;
  bool started_ = false, stopped_ = false;
  std::thread thread_;
};

}  // namespace chaserig::acquisition
