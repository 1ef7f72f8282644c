// Finding a session's motion file and its fit, for the commands that analyse one.
#include "experiments/session_input.hpp"

#include <string>

#include "acquisition/dataset/bids_paths.hpp"
#include "experiments/session_fit.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

fs::path resolve_motion_tsv(const fs::path& session) {
  if (!fs::exists(session)) throw InputError(session.string() + ": no such file or folder");
  fs::path found;
  if (fs::is_directory(session)) {
    int count = 0;
    for (const auto& e : fs::recursive_directory_iterator(session)) {
      if (e.path().string().find("/derivatives/") != std::string::npos) continue;
      if (acquisition::is_motion_tsv(e.path())) {
        found = e.path();
        ++count;
      }
    }
    if (count != 1) {
      throw InputError(session.string() + ": holds " + std::to_string(count) +
                       " _motion.tsv files; name one session (a _motion.tsv or its folder)");
    }
  } else {
    found = session;
  }
  try {
    acquisition::paths_from_motion_tsv(found);
  } catch (const std::invalid_argument& e) {
    throw InputError(found.string() + ": " + e.what());
  }
  return found;
}

fs::path required_events_tsv(const fs::path& motion_tsv) {
  const fs::path events = acquisition::paths_from_motion_tsv(motion_tsv).events_tsv();
  if (!fs::exists(events)) {
    throw InputError(motion_tsv.string() + ": the session has no events file (" + events.string() +
                     "): the targets shown are needed");
  }
  return events;
}

nlohmann::json fit_of_session(const fs::path& motion_tsv) {
  FitRequest req;
  req.motion_tsv = motion_tsv;
  req.events_tsv = required_events_tsv(motion_tsv);
  const fs::path cached = fit_json_path(motion_tsv);
  nlohmann::json fit;
  std::string where = motion_tsv.string();
  if (fs::exists(cached) && fs::last_write_time(cached) >= fs::last_write_time(motion_tsv)) {
    fit = read_json_file(cached);
    where = cached.string();
  } else {
    try {
      fit = fit_session(req);
    } catch (const InputError&) {
      throw;  // names its file already
    } catch (const std::runtime_error& e) {
      // The decomposition's own refusals ("too short: ...") know no file.
      throw InputError(motion_tsv.string() + ": cannot fit: " + e.what());
    }
  }
  for (const char* field : {"submovements", "stimuli"}) {
    if (!fit.contains(field) || !fit[field].is_array() || fit[field].empty()) {
      throw InputError(where + ": field '" + field +
                       "' is empty: the session is too short (or too still) to fit");
    }
  }
  return fit;
}

}  // namespace chaserig::experiments
