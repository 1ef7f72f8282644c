// Reading a session for the report: its events and its fit (session_input.hpp), with
// the stimuli matched once so the figures and the model see the same reaches.
#include "experiments/session_analysis.hpp"

#include <algorithm>

#include "acquisition/dataset/bids_paths.hpp"
#include "experiments/session_fit.hpp"
#include "experiments/session_input.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/fit_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;
namespace acq = acquisition;

std::vector<fs::path> motion_files_of_folder(const fs::path& folder) {
  std::vector<fs::path> found;
  for (const fs::path& dir : {folder, folder / "motion"}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && acq::is_motion_tsv(e.path())) found.push_back(e.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::string SessionAnalysis::label() const {
  std::string out = "sub-";
  out += subject;
  out += " ses-";
  out += session;
  return out;
}

SessionAnalysis analyse_session(const fs::path& motion_tsv) {
  SessionAnalysis a;
  a.motion_tsv = motion_tsv;
  a.recording = acq::read_motion(motion_tsv);
  a.subject = a.recording.paths.subject;
  a.session = a.recording.paths.session;
  a.events = acq::read_events(required_events_tsv(motion_tsv));
  if (a.events.empty()) {
    throw InputError(a.recording.paths.events_tsv().string() +
                     ": no targets: the session has no events to report on");
  }
  a.fit = fit_of_session(motion_tsv);
  const fs::path existing = fit_json_path(motion_tsv);
  if (fs::exists(existing) && fs::last_write_time(existing) >= fs::last_write_time(motion_tsv))
    a.fit_json = existing;
  try {
    a.input = fitting::session_from_fit_json(
        a.fit, a.fit_json.empty() ? motion_tsv.string() : a.fit_json.string());
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  a.features =
      fitting::subject_features(fitting::match_stimuli(a.input.submovements, a.input.stimuli));
  return a;
}

fitting::ModelFit model_of(const std::vector<const SessionAnalysis*>& sessions,
                           const std::string& where) {
  fitting::SubjectFeatures pooled;
  for (const SessionAnalysis* s : sessions) pooled.append(s->features);
  try {
    return fitting::fit_model(pooled);
  } catch (const std::exception& e) {
    throw InputError(where + ": too short to fit the subject model: " + e.what());
  }
}

}  // namespace chaserig::experiments
