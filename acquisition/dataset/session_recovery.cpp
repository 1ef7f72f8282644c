// Recovery of interrupted sessions. A session is interrupted when its _events.json still says
// the recording is in progress (the writer sets the real stop reason only when it closes).
#include "acquisition/dataset/session_recovery.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_format.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "acquisition/dataset/session_writer.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition {

namespace fs = std::filesystem;

namespace {

std::string utc_now_iso() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool in_progress(const nlohmann::json& events_sidecar) {
  const auto rig = events_sidecar.find("ChaseRig");
  if (rig == events_sidecar.end() || !rig->contains("StopReason")) return true;
  const auto& reason = (*rig)["StopReason"];
  return !reason.is_string() || reason.get<std::string>().rfind("recording", 0) == 0;
}

}  // namespace

RecoveryReport recover_session(const fs::path& session_dir) {
  const fs::path motion_dir = session_dir / "motion";
  if (!fs::is_directory(motion_dir)) {
    throw InputError(session_dir.string() +
                     ": not a session folder (expected sub-ID/ses-ID with motion/ inside)");
  }
  std::vector<fs::path> motion_files;
  for (const auto& entry : fs::directory_iterator(motion_dir)) {
    if (is_motion_tsv(entry.path())) motion_files.push_back(entry.path());
  }
  if (motion_files.empty()) {
    throw InputError(motion_dir.string() + ": no _motion.tsv file to recover");
  }
  std::sort(motion_files.begin(), motion_files.end());
  // A study's session holds one recording per run, each closed (or not) on its own.
  std::vector<std::optional<int>> runs;
  for (const auto& f : motion_files) {
    const auto run = paths_from_motion_tsv(f).run;
    if (std::find(runs.begin(), runs.end(), run) == runs.end()) runs.push_back(run);
  }
  RecoveryReport total;
  total.state = SessionState::ClosedNormally;
  for (const auto& run : runs) {
    SessionPaths p = paths_from_motion_tsv(motion_files.front());
    p.run = run;
    const RecoveryReport r = recover_recording(p);
    total.motion_files.insert(total.motion_files.end(), r.motion_files.begin(),
                              r.motion_files.end());
    if (r.state == SessionState::Interrupted) {
      total.state = SessionState::Interrupted;
      total.samples += r.samples;
      total.events += r.events;
      total.truncated_bytes += r.truncated_bytes;
      total.last_latency_s = std::max(total.last_latency_s, r.last_latency_s);
    } else if (r.state == SessionState::AlreadyRecovered &&
               total.state == SessionState::ClosedNormally) {
      total.state = SessionState::AlreadyRecovered;
      total.recovered_at = r.recovered_at;
    }
  }
  return total;
}

RecoveryReport recover_recording(const SessionPaths& paths) {
  RecoveryReport report;
  for (const auto& entry : fs::directory_iterator(paths.motion_dir())) {
    if (is_motion_tsv(entry.path()) && paths_from_motion_tsv(entry.path()).run == paths.run) {
      report.motion_files.push_back(entry.path());
    }
  }
  if (report.motion_files.empty()) {
    throw InputError(paths.motion_dir().string() + ": no " + paths.prefix() +
                     " motion file to recover");
  }
  std::sort(report.motion_files.begin(), report.motion_files.end());
  if (!fs::exists(paths.events_json())) {
    throw InputError(paths.events_json().string() + ": missing; cannot tell the state");
  }
  nlohmann::json events_sidecar = read_json_file(paths.events_json());
  if (events_sidecar.contains("ChaseRig") && !events_sidecar["ChaseRig"].is_object()) {
    throw InputError(paths.events_json().string() + ": field 'ChaseRig' must be an object");
  }
  if (!in_progress(events_sidecar)) {
    // A recovered session is closed too: its Interruption note says that recover closed it.
    const auto& rig = events_sidecar["ChaseRig"];
    const auto note = rig.find("Interruption");
    const bool recovered = note != rig.end() && note->is_object() && note->contains("RecoveredAt");
    report.state = recovered ? SessionState::AlreadyRecovered : SessionState::ClosedNormally;
    if (recovered && (*note)["RecoveredAt"].is_string()) {
      report.recovered_at = (*note)["RecoveredAt"].get<std::string>();
    }
    return report;
  }

  for (const auto& motion : report.motion_files) {
    // Cut a torn last row: everything after the last newline is a half-written sample.
    const std::string text = read_text_file(motion);
    const auto last_newline = text.rfind('\n');
    const std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
    if (keep < text.size()) {
      report.truncated_bytes += text.size() - keep;
      write_file_atomically(motion, text.substr(0, keep));
    }
    const MotionRecording rec = read_motion(motion);
    report.samples += rec.latency_s.size();
    if (!rec.latency_s.empty()) {
      report.last_latency_s = std::max(report.last_latency_s, rec.latency_s.back());
    }
    const SessionPaths p = paths_from_motion_tsv(motion);
    nlohmann::json sidecar =
        fs::exists(p.motion_json()) ? read_json_file(p.motion_json()) : nlohmann::json::object();
    if (!sidecar.contains("TaskName")) sidecar["TaskName"] = kTaskLabel;
    if (!sidecar.contains("SamplingFrequency")) sidecar["SamplingFrequency"] = 0.0;
    sidecar["RecordingDuration"] = rec.latency_s.empty() ? 0.0 : rec.latency_s.back();
    // The rows on disk are all that is known now: transport drops were counted in memory only.
    SessionTotals totals;
    totals.samples = rec.latency_s.size();
    if (!rec.latency_s.empty()) {
      totals.first_latency_s = rec.latency_s.front();
      totals.last_latency_s = rec.latency_s.back();
    }
    if (totals.effective_rate_hz() > 0) {
      sidecar["SamplingFrequencyEffective"] = totals.effective_rate_hz();
    }
    write_json_atomically(p.motion_json(), sidecar);
  }

  std::vector<TargetEvent> events =
      fs::exists(paths.events_tsv()) ? read_events(paths.events_tsv()) : std::vector<TargetEvent>{};
  // A study's run keeps its block columns (the header says, also when no target was shown).
  bool with_block = false;
  if (fs::exists(paths.events_tsv())) {
    const std::string text = read_text_file(paths.events_tsv());
    with_block = text.substr(0, text.find('\n')).find("\tblock\t") != std::string::npos;
  }
  std::string table = events_header(with_block);
  for (auto& e : events) {
    e.duration_s = std::max(0.0, std::min(e.duration_s, report.last_latency_s - e.onset_s));
    table += event_row(e);
  }
  write_file_atomically(paths.events_tsv(), table);
  report.events = events.size();

  auto& rig = events_sidecar["ChaseRig"];
  rig["StopReason"] = "interrupted; closed by chaserig recover";
  rig["Samples"] = report.samples;
  rig["Events"] = report.events;
  rig["Interruption"] = {{"RecoveredAt", utc_now_iso()},
                         {"LastSample_s", report.last_latency_s},
                         {"TruncatedBytes", report.truncated_bytes},
                         {"Note",
                          "The recording stopped without closing; every sample that reached the "
                          "disk is kept. Event durations end at the last sample."}};
  write_json_atomically(paths.events_json(), events_sidecar);
  return report;
}

}  // namespace chaserig::acquisition
