// Session fitting glue: session files in, the fitting library in the middle, FIT_JSON out.
// The fitting library knows nothing of files; this is where BIDS sessions meet it.
#include "experiments/session_fit.hpp"

#include <algorithm>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/fit_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;
namespace acq = acquisition;

namespace {

// Moves the samples out of `rec` (a FIT_JSON needs only its paths, warnings and frame after), so
// an hour's session is held once, not twice.
fitting::RawTrajectory take_trajectory(acq::MotionRecording& rec) {
  fitting::RawTrajectory raw;
  raw.t_s = std::move(rec.latency_s);
  raw.position_m = std::move(rec.finger_m);
  raw.valid = std::move(rec.valid);
  return raw;
}

std::vector<fitting::Stimulus> stimuli_of(const fs::path& events_tsv) {
  std::vector<fitting::Stimulus> stimuli;
  for (const auto& e : acq::read_events(events_tsv)) {
    stimuli.push_back({e.index, e.onset_s, {e.x_m, e.y_m, 0.0}});
  }
  return stimuli;
}

nlohmann::json fit_json(fitting::Decomposition& d, const std::vector<fitting::Stimulus>& stimuli,
                        const fs::path& motion, const acq::MotionRecording& rec,
                        const std::vector<std::string>& frame_warnings) {
  nlohmann::json stimuli_json = nlohmann::json::array();
  if (!stimuli.empty()) {
    const auto matching = fitting::match_stimuli(d.submovements, stimuli);
    stimuli_json = fitting::stimuli_to_json(stimuli, matching);
  }
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : d.targets)
    targets.push_back({{"time", t.time_s}, {"position", t.position_m}});
  std::vector<std::string> warnings = frame_warnings;
  warnings.insert(warnings.end(), rec.warnings.begin(), rec.warnings.end());
  warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
  return {
      {"method", fitting::method_name(d.method)},
      {"threshold", d.threshold},
      {"overlap_moves", d.refit_overlaps},
      {"velocity_fit_rate_hz", d.velocity_fit_rate_hz},
      {"e_normalized", d.e_normalized},
      {"submovements", fitting::submovements_to_json(d.submovements)},
      {"targets", targets},
      {"stimuli", stimuli_json},
      {"position_noise_m", d.position_noise_m},
      {"source", motion.string()},
      // As the positions were read: a session that does not say is read as screen frame.
      {"position_frame", acq::to_string(rec.position_frame.value_or(acq::PositionFrame::Screen))},
      {"time_base", "latency: seconds since session start"},
      {"warnings", warnings}};
}

std::optional<fs::path> default_events(const fs::path& motion_tsv) {
  const auto events = acq::paths_from_motion_tsv(motion_tsv).events_tsv();
  return fs::exists(events) ? std::optional<fs::path>(events) : std::nullopt;
}

fs::path fit_root(const fs::path& dataset) { return dataset / "derivatives" / "chaserig-fit"; }

// The derivative folder's own dataset_description.json, which BIDS requires of a derivative.
// Every run (every shard of one) writes the same bytes by an atomic rename, so shards running at
// once never see a partial file, whichever renames last.
void describe_fit_derivatives(const fs::path& dataset) {
  const fs::path root = fit_root(dataset);
  fs::create_directories(root);
  if (fs::exists(root / "dataset_description.json")) return;
  const nlohmann::json generated_by = {
      {"Name", "chaserig"},
      {"Version", "0.1.0"},
      {"Description",
       "chaserig fit: minimum-jerk submovements, reach targets and stimulus "
       "matches of each session (FIT_JSON)"}};
  write_json_atomically(root / "dataset_description.json",
                        {{"Name", "ChaseRig submovement fits"},
                         {"BIDSVersion", "1.9.0"},
                         {"DatasetType", "derivative"},
                         {"GeneratedBy", nlohmann::json::array({generated_by})}});
}

}  // namespace

std::vector<std::string> position_frame_warnings(const acq::MotionRecording& rec,
                                                 const fs::path& motion_tsv,
                                                 bool allow_capture_frame) {
  if (!rec.position_frame) {
    return {
        "channels.tsv does not state the positions' reference_frame: read as the screen "
        "frame, as the dataset contract says for sessions written by other tools"};
  }
  switch (*rec.position_frame) {
    case acq::PositionFrame::Screen:
      return {};
    case acq::PositionFrame::Unknown:
      return {
          "the positions' frame is unknown (e.g. import csv without --frame): targets are "
          "matched as if the positions were in the screen frame"};
    case acq::PositionFrame::Capture:
      if (!allow_capture_frame) {
        throw InputError(motion_tsv.string() +
                         ": positions are in the device's capture frame, not the screen frame, "
                         "so they cannot be matched to the targets; record through a calibration "
                         "(chaserig run --calibration CALIB_JSON), or pass --allow-capture-frame "
                         "to fit anyway");
      }
      return {
          "POSITIONS ARE IN THE DEVICE'S CAPTURE FRAME, NOT THE SCREEN FRAME "
          "(--allow-capture-frame): targets were matched against positions in another "
          "frame, so stimuli, reaction times and any model fitted from this file are "
          "meaningless"};
  }
  return {};
}

nlohmann::json fit_session(const FitRequest& req) {
  acq::MotionRecording rec = acq::read_motion(req.motion_tsv);
  const auto frame_warnings = position_frame_warnings(rec, req.motion_tsv, req.allow_capture_frame);
  const auto events = req.events_tsv ? req.events_tsv : default_events(req.motion_tsv);
  const auto stimuli = events ? stimuli_of(*events) : std::vector<fitting::Stimulus>{};
  fitting::Decomposition d = fitting::decompose(take_trajectory(rec), req.options);
  return fit_json(d, stimuli, req.motion_tsv, rec, frame_warnings);
}

fs::path fit_json_path(const fs::path& motion_tsv) {
  const auto p = acq::paths_from_motion_tsv(motion_tsv);
  return fit_root(p.dataset) / ("sub-" + p.subject) / ("ses-" + p.session) / p.tracked("_fit.json");
}

fs::path write_fit_derivative(const fs::path& motion_tsv, const nlohmann::json& fit) {
  describe_fit_derivatives(acq::paths_from_motion_tsv(motion_tsv).dataset);
  const fs::path out = fit_json_path(motion_tsv);
  fs::create_directories(out.parent_path());
  write_json_atomically(out, fit);
  return out;
}

std::vector<fs::path> dataset_motion_files(const fs::path& dataset) {
  std::vector<fs::path> motions;
  for (const auto& e : fs::recursive_directory_iterator(dataset)) {
    const fs::path rel = fs::relative(e.path(), dataset);
    const std::string top = rel.begin() == rel.end() ? "" : rel.begin()->string();
    if (top == "derivatives" || top == "sourcedata") continue;
    if (e.is_regular_file() && acq::is_motion_tsv(e.path())) motions.push_back(e.path());
  }
  std::sort(motions.begin(), motions.end());
  return motions;
}

DatasetFitResult fit_dataset(const fs::path& dataset, const fitting::DecomposeOptions& options,
                             bool allow_capture_frame, const DatasetShard& shard,
                             Progress* progress) {
  std::vector<fs::path> motions = dataset_motion_files(dataset);
  if (motions.empty()) throw InputError(dataset.string() + ": no sessions to fit");

  DatasetFitResult result;
  result.dataset_sessions = motions.size();
  motions = sessions_of_shard(motions, shard);
  std::vector<fitting::RawTrajectory> raws;
  std::vector<acq::MotionRecording> recs;
  std::vector<std::vector<std::string>> frame_warnings;
  std::vector<fs::path> readable;
  for (const auto& m : motions) {
    try {
      acq::MotionRecording rec = acq::read_motion(m);
      auto warnings = position_frame_warnings(rec, m, allow_capture_frame);
      raws.push_back(take_trajectory(rec));
      recs.push_back(std::move(rec));
      frame_warnings.push_back(std::move(warnings));
      readable.push_back(m);
    } catch (const std::exception& e) {
      result.failures.push_back(e.what());
    }
  }
  if (progress) progress->start(raws.size());
  auto fits = fitting::decompose_batch(raws, options, 0, [progress] {
    if (progress) progress->advance();
  });
  if (progress) progress->finish();
  describe_fit_derivatives(dataset);
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (!fits[i].error.empty()) {
      result.failures.push_back(readable[i].string() + ": " + fits[i].error);
      continue;
    }
    try {
      const auto events = default_events(readable[i]);
      const auto stimuli = events ? stimuli_of(*events) : std::vector<fitting::Stimulus>{};
      const auto fit = fit_json(fits[i].result, stimuli, readable[i], recs[i], frame_warnings[i]);
      result.written.push_back(write_fit_derivative(readable[i], fit));
      // Many sessions' warnings go to one terminal: each names its session.
      const acq::SessionPaths& p = recs[i].paths;
      for (const auto& w : fit["warnings"]) {
        result.warnings.push_back("sub-" + p.subject + "/ses-" + p.session + ": " +
                                  w.get<std::string>());
      }
    } catch (const std::exception& e) {
      result.failures.push_back(readable[i].string() + ": " + e.what());
    }
  }
  return result;
}

fitting::ModelFit fit_model_files(const std::vector<fs::path>& fit_files,
                                  bool allow_capture_frame) {
  std::vector<fitting::SessionInput> sessions;
  std::vector<std::string> frame_warnings;
  for (const auto& f : fit_files) {
    const nlohmann::json fit = read_json_file(f);
    // FIT_JSONs from before sessions stated their frame carry no position_frame: screen frame.
    const auto frame =
        fit.is_object() && fit.contains("position_frame") && fit["position_frame"].is_string()
            ? acq::position_frame_from_string(fit["position_frame"].get<std::string>())
            : std::optional<acq::PositionFrame>(acq::PositionFrame::Screen);
    if (!frame) {
      throw InputError(f.string() + ": field 'position_frame' must be screen, capture or unknown");
    }
    if (*frame == acq::PositionFrame::Capture) {
      if (!allow_capture_frame) {
        throw InputError(f.string() +
                         ": fitted from positions in a device's capture frame, whose stimulus "
                         "matches mean nothing; fit a calibrated session (chaserig run "
                         "--calibration CALIB_JSON), or pass --allow-capture-frame");
      }
      frame_warnings.push_back(f.string() +
                               ": FITTED FROM CAPTURE-FRAME POSITIONS (--allow-capture-frame): "
                               "the model's reach and target parameters are meaningless");
    } else if (*frame == acq::PositionFrame::Unknown) {
      frame_warnings.push_back(f.string() +
                               ": fitted from positions in an unknown frame, matched to the "
                               "targets as if in the screen frame");
    }
    sessions.push_back(fitting::session_from_fit_json(fit, f.string()));
  }
  fitting::ModelFit model = fitting::fit_model(sessions);
  model.warnings.insert(model.warnings.begin(), frame_warnings.begin(), frame_warnings.end());
  return model;
}

}  // namespace chaserig::experiments
