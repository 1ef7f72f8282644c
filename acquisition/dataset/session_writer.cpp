// Motion-BIDS session writing: file layout, channels, sidecars and incremental rows.
// Numbers are printed with fixed decimals so that a replayed session reprints the same text.
#include "acquisition/dataset/session_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_format.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition {

namespace fs = std::filesystem;

double SessionTotals::effective_rate_hz() const {
  const double span = last_latency_s - first_latency_s;
  const std::uint64_t n = samples + dropped;
  return (n > 1 && span > 0.0) ? static_cast<double>(n - 1) / span : 0.0;
}

bool ensure_dataset_files(const fs::path& dataset, const std::string& subject) {
  fs::create_directories(dataset);
  const fs::path description = dataset / "dataset_description.json";
  if (!fs::exists(description)) {
    write_json_atomically(description,
                          {{"Name", "ChaseRig hand-chasing sessions"},
                           {"BIDSVersion", "1.9.0"},
                           {"DatasetType", "raw"},
                           {"GeneratedBy", {{{"Name", "ChaseRig"}, {"Version", "0.1.0"}}}}});
  }
  const fs::path readme = dataset / "README";
  if (!fs::exists(readme)) {
    write_file_atomically(readme,
                          "Hand-chasing sessions recorded with ChaseRig: a target jumps on a "
                          "monitor and the subject chases it with the index fingertip.\n"
                          "Positions are in metres; each session's channels.tsv states their "
                          "frame (reference_frame): screen is the screen frame (origin at the "
                          "bottom-left corner of the active area, x right, y up, z toward the "
                          "subject), capture a tracking device's own frame.\n");
  }
  const fs::path participants = dataset / "participants.tsv";
  std::string table =
      fs::exists(participants) ? read_text_file(participants) : std::string("participant_id\n");
  const std::string row = "sub-" + subject;
  bool present = false;
  std::size_t pos = 0;
  while (pos < table.size()) {
    const auto end = table.find('\n', pos);
    const std::string line = table.substr(pos, end - pos);
    present = present || line.substr(0, line.find('\t')) == row;
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  if (!present) {
    if (!table.empty() && table.back() != '\n') table += '\n';
    write_file_atomically(participants, table + row + "\n");
  }
  return !present;
}

SessionWriter::SessionWriter(SessionPaths paths, SessionMetadata metadata)
    : paths_(std::move(paths)), metadata_(std::move(metadata)) {
  check_bids_label(paths_.subject, "subject");
  check_bids_label(paths_.session, "session");
  check_bids_label(paths_.tracksys, "tracking system");
  if (fs::exists(paths_.motion_tsv()) || fs::exists(paths_.events_tsv())) {
    throw OutputError(paths_.session_dir().string() +
                      ": session already recorded; choose another --session or remove it");
  }
  try {
    added_subject_ = ensure_dataset_files(paths_.dataset, paths_.subject);
    fs::create_directories(paths_.motion_dir());
  } catch (const fs::filesystem_error& e) {
    throw OutputError(paths_.session_dir().string() + ": cannot create the session: " + e.what());
  }

  write_file_atomically(paths_.channels_tsv(), channels_tsv_text(session_channels(
                                                   metadata_.channels, metadata_.position_frame)));
  write_json_atomically(paths_.channels_json(), channels_sidecar(metadata_.channels));
  write_json_atomically(paths_.events_json(), events_sidecar_with_run());
  write_json_atomically(paths_.motion_json(), motion_sidecar());
  motion_ = std::make_unique<AppendFile>(paths_.motion_tsv());
  events_ = std::make_unique<AppendFile>(paths_.events_tsv());
  events_->append(events_header(metadata_.blocks));
  events_->sync();
  last_flush_ = std::chrono::steady_clock::now();
  sync_ = std::make_unique<BackgroundSync>(
      std::vector<std::pair<int, std::string>>{
          {motion_->descriptor(), paths_.motion_tsv().string()},
          {events_->descriptor(), paths_.events_tsv().string()}},
      kSyncInterval);
}

SessionWriter::~SessionWriter() {
  try {
    close();
  } catch (...) {
    // close() reports errors when called explicitly; a destructor must not throw.
  }
}

void SessionWriter::write_sample(double latency_s, const std::array<double, 3>& p, bool valid) {
  Sample s;
  s.position_m = p;
  s.valid = valid;
  write_sample(latency_s, s, 0);
}

void SessionWriter::write_sample(double latency_s, const Sample& sample, TimeNs t0) {
  const auto& p = sample.position_m;
  const bool valid =
      sample.valid && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  if (valid == sample.valid) {
    motion_->append(motion_row(latency_s, sample, metadata_.channels, t0));
  } else {
    Sample s = sample;  // rare: a non-finite position the guard did not see (an import)
    s.valid = false;
    motion_->append(motion_row(latency_s, s, metadata_.channels, t0));
  }
  if (totals_.samples == 0) totals_.first_latency_s = latency_s;
  totals_.last_latency_s = latency_s;
  ++totals_.samples;
  if (!valid) ++totals_.invalid;
}

void SessionWriter::write_event(const TargetEvent& e) {
  events_->append(event_row(e));
  events_->flush();
  last_event_ = e;
  durations_.push_back(e.duration_s);
  ++totals_.events;
}

void SessionWriter::finish_last_event(double end_s) {
  if (!last_event_) return;
  TargetEvent& e = *last_event_;
  const double measured = end_s - e.onset_s;
  TargetEvent finished = e;
  finished.duration_s = measured;
  if (event_row(e) != event_row(finished)) events_changed_ = true;
  e.duration_s = measured;
  durations_.back() = measured;
}

void SessionWriter::checkpoint() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ >= kFlushInterval) {
    motion_->flush();
    last_flush_ = now;
  }
  if (auto failed = sync_->error()) throw OutputError(*failed);
}

nlohmann::json SessionWriter::motion_sidecar() const {
  const std::vector<Channel> channels =
      session_channels(metadata_.channels, metadata_.position_frame);
  auto count = [&](const char* type) {
    return std::count_if(channels.begin(), channels.end(),
                         [&](const Channel& c) { return c.type == type; });
  };
  std::string description =
      "A circle jumps to a random place after a random interval; the subject chases its centre "
      "with the index fingertip. ";
  switch (metadata_.position_frame) {
    case PositionFrame::Screen:
      description +=
          "Positions in the screen frame: metres from the bottom-left corner of the display's "
          "active area, x right, y up, z toward the subject.";
      break;
    case PositionFrame::Capture:
      description +=
          "Positions in the tracking device's own frame (metres), not mapped to the screen: "
          "calibrate (chaserig calibrate) and record with --calibration to compare them with "
          "the targets.";
      break;
    case PositionFrame::Unknown:
      description += "Positions in metres, in a frame the data's source did not state.";
      break;
  }
  if (metadata_.display.is_object()) {
    description += " Display " + metadata_.display.value("width_px", nlohmann::json()).dump() +
                   "x" + metadata_.display.value("height_px", nlohmann::json()).dump() + " px, " +
                   metadata_.display.value("width_m", nlohmann::json()).dump() + " m x " +
                   metadata_.display.value("height_m", nlohmann::json()).dump() + " m.";
  }
  nlohmann::json j = {
      {"TaskName", kTaskLabel},
      {"TaskDescription", description},
      {"SamplingFrequency", metadata_.nominal_rate_hz > 0 ? metadata_.nominal_rate_hz : 0.0},
      {"SamplingFrequencyEffective",
       totals_.samples > 1 ? totals_.effective_rate_hz() : metadata_.nominal_rate_hz},
      {"TrackingSystemName", metadata_.tracking_system_name},
      {"Manufacturer", metadata_.manufacturer.empty() ? "n/a" : metadata_.manufacturer},
      {"SoftwareVersions", "ChaseRig 0.1.0"},
      {"RecordingType", "continuous"},
      {"MotionChannelCount", channels.size()},
      {"POSChannelCount", count("POS")},
      {"LATENCYChannelCount", count("LATENCY")},
      {"TrackedPointsCount", 1},
      {"RecordingDuration", totals_.last_latency_s},
      {"MissingValues", "n/a"},
  };
  if (!metadata_.model.empty()) j["ManufacturersModelName"] = metadata_.model;
  if (count("ORNT")) j["ORNTChannelCount"] = count("ORNT");
  if (count("MISC")) j["MISCChannelCount"] = count("MISC");
  return j;
}

nlohmann::json SessionWriter::events_sidecar_with_run() const {
  nlohmann::json j = events_sidecar(metadata_.blocks);
  nlohmann::json rig = metadata_.chaserig.is_null() ? nlohmann::json::object() : metadata_.chaserig;
  if (metadata_.display.is_object()) {
    j["StimulusPresentation"] = {
        {"SoftwareName", "ChaseRig"},
        {"SoftwareVersion", "0.1.0"},
        {"ScreenResolution", {metadata_.display["width_px"], metadata_.display["height_px"]}},
        {"ScreenSize", {metadata_.display["width_m"], metadata_.display["height_m"]}}};
    if (screen_refresh_hz_) j["StimulusPresentation"]["ScreenRefreshRate"] = *screen_refresh_hz_;
    rig["Display"] = metadata_.display;
  }
  rig["PositionFrame"] = to_string(metadata_.position_frame);
  rig["Samples"] = totals_.samples;
  rig["InvalidSamples"] = totals_.invalid;
  rig["DroppedSamples"] = totals_.dropped;
  rig["Events"] = totals_.events;
  j["ChaseRig"] = rig;
  return j;
}

void SessionWriter::discard() {
  if (closed_) return;
  closed_ = true;
  sync_->stop();
  motion_->close();
  events_->close();
  std::error_code ec;
  for (const fs::path& f : {paths_.motion_tsv(), paths_.events_tsv(), paths_.channels_tsv(),
                            paths_.channels_json(), paths_.events_json(), paths_.motion_json()}) {
    fs::remove(f, ec);
  }
  // Folders from the innermost out, each only if nothing else is in it (fs::remove refuses).
  const fs::path subject_dir = paths_.dataset / ("sub-" + paths_.subject);
  const fs::path raw_dir = paths_.raw_capture("x").parent_path();
  for (const fs::path& d :
       {paths_.motion_dir(), paths_.session_dir(), subject_dir, raw_dir, raw_dir.parent_path(),
        raw_dir.parent_path().parent_path(), paths_.dataset / "sourcedata"}) {
    fs::remove(d, ec);
  }
  if (!added_subject_ || fs::exists(subject_dir)) return;
  const fs::path participants = paths_.dataset / "participants.tsv";
  std::istringstream table(read_text_file(participants));
  std::string kept;
  for (std::string line; std::getline(table, line);) {
    if (line.substr(0, line.find('\t')) != "sub-" + paths_.subject) kept += line + "\n";
  }
  write_file_atomically(participants, kept);
}

void SessionWriter::set_started_at(double unix_s) {
  metadata_.chaserig["StartedAtUnix_s"] = unix_s;
  write_json_atomically(paths_.events_json(), events_sidecar_with_run());
}

void SessionWriter::close(const nlohmann::json& extra) {
  if (closed_) return;
  closed_ = true;
  sync_->stop();  // before the descriptors close; close() syncs each file itself
  motion_->close();
  events_->close();
  if (events_changed_) {
    std::ifstream appended(paths_.events_tsv(), std::ios::binary);
    write_stream_atomically(paths_.events_tsv(), [&](AppendFile& out) {
      std::string line;
      if (std::getline(appended, line)) out.append(line + "\n");  // the header
      for (std::size_t k = 0; k < durations_.size() && std::getline(appended, line); ++k) {
        out.append(with_event_duration(line, durations_[k]) + "\n");
      }
    });
  }
  if (extra.is_object()) {
    if (metadata_.chaserig.is_null()) metadata_.chaserig = nlohmann::json::object();
    metadata_.chaserig.update(extra);
  }
  write_json_atomically(paths_.motion_json(), motion_sidecar());
  write_json_atomically(paths_.events_json(), events_sidecar_with_run());
}

}  // namespace chaserig::acquisition
