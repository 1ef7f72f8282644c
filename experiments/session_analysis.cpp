// Reading a session for the report: the SESSION argument resolved, the FIT_JSON found or made,
// the stimuli matched once so the figures and the model see the same reaches.
#include "experiments/session_analysis.hpp"

#include <algorithm>

#include "acquisition/dataset/bids_paths.hpp"
#include "experiments/session_fit.hpp"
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

fs::path motion_tsv_of_session(const fs::path& session) {
  if (fs::is_regular_file(session)) {
    if (!acq::is_motion_tsv(session)) {
      throw InputError(session.string() +
                       ": not a session's _motion.tsv (nor a session folder holding one)");
    }
    return session;
  }
  if (!fs::is_directory(session)) throw InputError(session.string() + ": no such session");
  const auto found = motion_files_of_folder(session);
  if (found.empty()) throw InputError(session.string() + ": holds no _motion.tsv");
  if (found.size() > 1) {
    throw InputError(session.string() + ": holds " + std::to_string(found.size()) +
                     " _motion.tsv files; name one");
  }
  return found.front();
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
  const fs::path events = a.recording.paths.events_tsv();
  if (!fs::exists(events)) {
    throw InputError(motion_tsv.string() + ": the session has no events file (" +
                     events.filename().string() +
                     "): the report needs the targets shown to match the reaches to them");
  }
  a.events = acq::read_events(events);
  if (a.events.empty()) {
    throw InputError(events.string() + ": no targets: the session has no events to report on");
  }
  const fs::path existing = fit_json_path(motion_tsv);
  try {
    if (fs::exists(existing)) {
      a.fit = read_json_file(existing);
      a.fit_json = existing;
    } else {
      FitRequest request;
      request.motion_tsv = motion_tsv;
      a.fit = fit_session(request);
    }
    a.input = fitting::session_from_fit_json(
        a.fit, a.fit_json.empty() ? motion_tsv.string() : a.fit_json.string());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(motion_tsv.string() + ": cannot be fitted (too short or without " +
                     "movement?): " + e.what());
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
