// Session fitting glue: session files in, the fitting library in the middle, FIT_JSON out.
// The fitting library knows nothing of files; this is where BIDS sessions meet it.
#include "experiments/session_fit.hpp"

#include <stdexcept>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/fit_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;
namespace acq = acquisition;

namespace {

fitting::RawTrajectory trajectory_of(const acq::MotionRecording& rec) {
  fitting::RawTrajectory raw;
  raw.t_s = rec.latency_s;
  raw.position_m.reserve(rec.finger_m.size());
  for (const auto& p : rec.finger_m) raw.position_m.push_back({p[0], p[1], p[2]});
  raw.valid = rec.valid;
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
                        const fs::path& motion, const std::vector<std::string>& read_warnings) {
  nlohmann::json stimuli_json = nlohmann::json::array();
  if (!stimuli.empty()) {
    const auto matching = fitting::match_stimuli(d.submovements, stimuli);
    stimuli_json = fitting::stimuli_to_json(stimuli, matching);
  }
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : d.targets)
    targets.push_back({{"time", t.time_s}, {"position", t.position_m}});
  std::vector<std::string> warnings = read_warnings;
  warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
  return {{"method", fitting::method_name(d.method)},
          {"threshold", d.threshold},
          {"e_normalized", d.e_normalized},
          {"submovements", fitting::submovements_to_json(d.submovements)},
          {"targets", targets},
          {"stimuli", stimuli_json},
          {"position_noise_m", d.position_noise_m},
          {"source", motion.string()},
          {"time_base", "latency: seconds since session start"},
          {"warnings", warnings}};
}

std::optional<fs::path> default_events(const fs::path& motion_tsv) {
  const auto events = acq::paths_from_motion_tsv(motion_tsv).events_tsv();
  return fs::exists(events) ? std::optional<fs::path>(events) : std::nullopt;
}

}  // namespace

nlohmann::json fit_session(const FitRequest& req) {
  const acq::MotionRecording rec = acq::read_motion(req.motion_tsv);
  const auto events = req.events_tsv ? req.events_tsv : default_events(req.motion_tsv);
  const auto stimuli = events ? stimuli_of(*events) : std::vector<fitting::Stimulus>{};
  fitting::Decomposition d = fitting::decompose(trajectory_of(rec), req.options);
  return fit_json(d, stimuli, req.motion_tsv, rec.warnings);
}

fs::path fit_json_path(const fs::path& motion_tsv) {
  const auto p = acq::paths_from_motion_tsv(motion_tsv);
  return p.dataset / "derivatives" / "chaserig-fit" / ("sub-" + p.subject) / ("ses-" + p.session) /
         (p.prefix() + "_tracksys-" + p.tracksys + "_fit.json");
}

DatasetFitResult fit_dataset(const fs::path& dataset, const fitting::DecomposeOptions& options) {
  std::vector<fs::path> motions;
  for (const auto& e : fs::recursive_directory_iterator(dataset)) {
    const bool in_derivatives = e.path().string().find("/derivatives/") != std::string::npos;
    if (!in_derivatives && acq::is_motion_tsv(e.path())) {
      motions.push_back(e.path());
    }
  }
  if (motions.empty()) throw std::runtime_error(dataset.string() + ": no sessions to fit");
  std::sort(motions.begin(), motions.end());

  DatasetFitResult result;
  std::vector<fitting::RawTrajectory> raws;
  std::vector<acq::MotionRecording> recs;
  std::vector<fs::path> readable;
  for (const auto& m : motions) {
    try {
      recs.push_back(acq::read_motion(m));
      raws.push_back(trajectory_of(recs.back()));
      readable.push_back(m);
    } catch (const std::exception& e) {
      result.failures.push_back(e.what());
    }
  }
  auto fits = fitting::decompose_batch(raws, options);
  const fs::path root = dataset / "derivatives" / "chaserig-fit";
  fs::create_directories(root);
  if (!fs::exists(root / "dataset_description.json")) {
    write_json_atomically(root / "dataset_description.json",
                          {{"Name", "ChaseRig submovement fits"},
                           {"BIDSVersion", "1.9.0"},
                           {"DatasetType", "derivative"},
                           {"GeneratedBy", {{{"Name", "chaserig fit"}, {"Version", "0.1.0"}}}}});
  }
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (!fits[i].error.empty()) {
      result.failures.push_back(readable[i].string() + ": " + fits[i].error);
      continue;
    }
    try {
      const auto events = default_events(readable[i]);
      const auto stimuli = events ? stimuli_of(*events) : std::vector<fitting::Stimulus>{};
      const fs::path out = fit_json_path(readable[i]);
      fs::create_directories(out.parent_path());
      write_json_atomically(out, fit_json(fits[i].result, stimuli, readable[i], recs[i].warnings));
      result.written.push_back(out);
    } catch (const std::exception& e) {
      result.failures.push_back(readable[i].string() + ": " + e.what());
    }
  }
  return result;
}

fitting::ModelFit fit_model_files(const std::vector<fs::path>& fit_files) {
  std::vector<fitting::SessionInput> sessions;
  for (const auto& f : fit_files) {
    sessions.push_back(fitting::session_from_fit_json(read_json_file(f), f.string()));
  }
  return fitting::fit_model(sessions);
}

}  // namespace chaserig::experiments
