// Reading a session's schedule and display back for a replay.
#include "acquisition/dataset/recorded_stimulus.hpp"

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition {

RecordedStimulus recorded_stimulus_of(const SessionPaths& session) {
  namespace fs = std::filesystem;
  RecordedStimulus r;
  if (fs::exists(session.events_tsv())) r.events = read_events(session.events_tsv());
  if (fs::exists(session.events_json())) {
    const auto sidecar = read_json_file(session.events_json());
    if (sidecar.contains("ChaseRig") && sidecar["ChaseRig"].is_object() &&
        sidecar["ChaseRig"].contains("Display")) {
      r.display = sidecar["ChaseRig"]["Display"];
    }
  }
  if (fs::exists(session.motion_json())) {
    const auto motion = read_json_file(session.motion_json());
    if (motion.is_object() && motion.contains("RecordingDuration") &&
        motion["RecordingDuration"].is_number()) {
      r.last_sample_s = motion["RecordingDuration"].get<double>();
    }
  }
  return r;
}

}  // namespace chaserig::acquisition
