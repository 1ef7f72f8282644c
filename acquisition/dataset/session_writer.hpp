// Writes one Motion-BIDS session incrementally: dataset files and sidecars at open, motion rows
// and events as they come (flushed often, fsynced on a thread of its own), final metadata at
// close.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/dataset/append_file.hpp"
#include "acquisition/dataset/background_sync.hpp"
#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/target_event.hpp"
#include "acquisition/sample.hpp"

namespace chaserig::acquisition {

// The BIDS schema forbids keys of our own in _motion.json, so the display geometry and the run
// facts go into _events.json: the standard StimulusPresentation object and a "ChaseRig" object.
struct SessionMetadata {
  std::string tracking_system_name;  // human-readable, e.g. "ChaseRig simulated subject"
  std::string manufacturer;
  std::string model;
  double nominal_rate_hz = 0.0;
  nlohmann::json display;   // {"width_px", "height_px", "width_m", "height_m"}
  nlohmann::json chaserig;  // run facts (device URI, seed, schedule)
  SampleChannels channels;  // what the device delivers beyond latency and position
  PositionFrame position_frame = PositionFrame::Screen;
  bool blocks = false;  // a study's run: its events carry block, trial and practice columns
};

struct SessionTotals {
  std::uint64_t samples = 0;  // rows written
  std::uint64_t invalid = 0;  // rows with n/a positions
  std::uint64_t dropped = 0;  // sequence gaps
  std::uint64_t events = 0;
  double first_latency_s = 0.0, last_latency_s = 0.0;
  double effective_rate_hz() const;
};

class SessionWriter {
 public:
  // Refuses to touch a session whose motion file already exists.
  SessionWriter(SessionPaths paths, SessionMetadata metadata);
  ~SessionWriter();

  void write_sample(double latency_s, const std::array<double, 3>& position_m, bool valid);
  // A device's sample with the channels it declared; extra times relative to `t0`.
  void write_sample(double latency_s, const Sample& s, TimeNs t0);
  void count_dropped(std::uint64_t n) { totals_.dropped += n; }
  // Events are appended at onset with their planned duration, so a killed run keeps every
  // target shown; finish_last_event() records the measured one, and close() rewrites the file.
  void write_event(const TargetEvent& e);
  void finish_last_event(double end_s);
  // The wall-clock time of latency 0, once the recording's clock starts (after the intro and
  // the device's start-up, which can take seconds): ChaseRig.StartedAtUnix_s of _events.json.
  void set_started_at(double unix_s);
  // The refresh rate the presenter measured, for StimulusPresentation.ScreenRefreshRate (Hz).
  void set_screen_refresh_rate(double hz) { screen_refresh_hz_ = hz; }
  // Call after every sample: hands rows to the kernel every kFlushInterval of wall time (so a
  // killed process loses at most that); a thread fsyncs every kSyncInterval (so a power cut
  // does), and its failure surfaces here as an OutputError.
  void checkpoint();
  // Final flush and the sidecars with the measured rate and the totals; `extra` merges into
  // the "ChaseRig" object of _events.json (stop reason, device faults).
  void close(const nlohmann::json& extra = {});
  // A session whose device never started: removes what this writer made (its files, the
  // folders left empty, the subject's participants row if it added it), so the same --session
  // can be tried again. Nothing was recorded, so nothing is lost.
  void discard();

  const SessionPaths& paths() const { return paths_; }
  const SessionTotals& totals() const { return totals_; }

  static constexpr std::chrono::milliseconds kFlushInterval{50};
  static constexpr std::chrono::milliseconds kSyncInterval{200};

 private:
  nlohmann::json motion_sidecar() const;
  nlohmann::json events_sidecar_with_run() const;

  SessionPaths paths_;
  SessionMetadata metadata_;
  std::unique_ptr<AppendFile> motion_;
  std::unique_ptr<AppendFile> events_;
  SessionTotals totals_;
  std::optional<TargetEvent> last_event_;
  // Every event's duration as finally known (8 bytes a target): close() rewrites the appended
  // rows with them, streaming, when one changed.
  std::vector<double> durations_;
  bool events_changed_ = false;
  std::optional<double> screen_refresh_hz_;
  std::chrono::steady_clock::time_point last_flush_;
  std::unique_ptr<BackgroundSync> sync_;  // motion and events files, until close
  bool closed_ = false;
  bool added_subject_ = false;
};

// The BIDS files a dataset needs once (dataset_description.json, README, participants.tsv);
// true when the subject's row was added now.
bool ensure_dataset_files(const std::filesystem::path& dataset, const std::string& subject);

}  // namespace chaserig::acquisition
