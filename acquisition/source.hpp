// The pull-based device interface every driver implements, what a driver declares about itself
// (SourceInfo), and what it is told about the run it joins. See DESIGN.md section 4.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/target_event.hpp"
#include "acquisition/frame_mapping.hpp"
#include "acquisition/sample.hpp"
#include "acquisition/target_feed.hpp"

namespace chaserig::acquisition {

// What a driver declares; the runner acts on these, never on the driver's name.
struct SourceInfo {
  std::string uri;
  std::string scheme;
  std::string tracking_system;  // BIDS tracksys label: letters and digits only
  std::string manufacturer;
  std::string model;
  std::string serial;
  double nominal_rate_hz = 0.0;  // 0: irregular or unknown
  bool live = false;             // paced by the world, not by the rig clock
  SampleChannels channels;       // what each sample carries beyond the fingertip position
  // The frame the positions come in: a tracker's own (Capture) unless the driver knows better.
  PositionFrame position_frame = PositionFrame::Capture;
  // Ground truth the driver writes under derivatives/ (the simulator's), for the summary.
  std::optional<std::filesystem::path> ground_truth;
};

// A recording's own stimulus (a replay's): the schedule it was shown and its display, which the
// run presents again instead of a new schedule.
struct RecordedStimulus {
  std::vector<TargetEvent> events;
  nlohmann::json display;  // {"width_px", "height_px", "width_m", "height_m"}, or null
  // The latency of the recording's last sample (its RecordingDuration), when it says: a replay
  // keeps every sample up to it, also when the recording ended with its device's stream.
  std::optional<double> last_sample_s;
};

// Where a recording goes, for devices that write derivatives (the simulator's ground truth).
struct SessionOutput {
  std::filesystem::path dataset;
  std::string subject;
  std::string session;
  // A live device writes its raw stream to SessionPaths::raw_capture(EXT) in its field's format
  // (pcap for network streams, hid-recorder text for HID), each record stamped with its arrival
  // on the rig clock relative to the driver's start() (the session start), so that `replay:` of
  // the file through the same parser gives the same samples. A replay does not write one again.
  bool keep_raw = true;
  std::optional<int> run;  // a study's block: the run entity of every file the device writes

  SessionPaths paths(std::string tracksys) const {
    return SessionPaths{dataset, subject, session, std::move(tracksys), run};
  }
};

struct SourceContext {
  Clock* clock = nullptr;
  TargetFeed* targets = nullptr;  // what the presenter has shown; null when there is no display
  std::optional<SessionOutput> output;
  std::array<double, 3> rest_position_m{};  // where a simulated hand starts (screen centre)
  std::uint64_t seed = 1;                   // the run's --seed, unless the URI gives one
  // The display's active area (width, height), for a device that is the display (a touch screen).
  std::optional<std::array<double, 2>> display_size_m;
  // The run's calibration (capture frame to screen), which the pipeline applies to every sample;
  // a device that needs the screen's place to measure at all reads it (one camera intersects
  // its viewing rays with a plane before the screen).
  std::optional<FrameMapping> to_screen;
};

// After a read error, whether a device that can be unplugged is back (see Source::await_return).
enum class DeviceReturn {
  NotExpected,  // not such a device: the pipeline's few immediate reopen attempts apply
  Absent,       // still gone: the session goes on without samples
  Back,         // present and settled: reopen it now
};

class Source {
 public:
  virtual ~Source() = default;
  virtual const SourceInfo& info() const = 0;
  // Throws with a clear message if the device cannot start; a wait for the device ends promptly
  // once interrupt_requested() (acquisition/interrupt.hpp). `origin_ns` is the session start on
  // the rig clock (the same on a reopen): a stream's times and a raw capture's stamps count from
  // it, so a replay of the capture gives the live run's latencies to the nanosecond.
  virtual void start(TimeNs origin_ns) = 0;
  virtual ReadStatus read(Sample& out, TimeNs timeout_ns) = 0;
  virtual void stop() = 0;  // idempotent; also called by the destructor of every driver
  virtual std::string error() const { return {}; }  // why the last read returned Error
  // A device that can leave and come back (USB, Bluetooth) waits up to `timeout_ns` after a read
  // error for its return, however long the absence; others keep the default.
  virtual DeviceReturn await_return(TimeNs /*timeout_ns*/) { return DeviceReturn::NotExpected; }
  // The stimulus of the recording this source replays, if it has one.
  virtual const RecordedStimulus* recorded_stimulus() const { return nullptr; }
  // Facts about the run a driver alone knows (negotiated protocol, clock mapping, packets
  // skipped), recorded at close in _events.json as ChaseRig.Device; empty: the URI stays there.
  virtual nlohmann::json session_facts() const { return {}; }
};

}  // namespace chaserig::acquisition
