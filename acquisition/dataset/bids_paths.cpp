// Motion-BIDS file naming for ChaseRig sessions.
#include "acquisition/dataset/bids_paths.hpp"

#include <cctype>
#include <regex>
#include <stdexcept>
#include <string_view>

namespace chaserig::acquisition {

namespace fs = std::filesystem;

fs::path SessionPaths::session_dir() const {
  return dataset / ("sub-" + subject) / ("ses-" + session);
}
fs::path SessionPaths::motion_dir() const { return session_dir() / "motion"; }
std::string SessionPaths::prefix() const {
  std::string p = "sub-" + subject + "_ses-" + session + "_task-" + kTaskLabel;
  if (run) {
    p += "_run-";
    p += std::to_string(*run);
  }
  return p;
}
// BIDS orders the entities task, tracksys, run: a run's tracked files are ..._tracksys-T_run-N_*.
std::string SessionPaths::tracked(const std::string& suffix) const {
  std::string name = "sub-" + subject + "_ses-" + session + "_task-" + kTaskLabel;
  name += "_tracksys-";
  name += tracksys;
  if (run) {
    name += "_run-";
    name += std::to_string(*run);
  }
  return name + suffix;
}
fs::path SessionPaths::motion_tsv() const { return motion_dir() / tracked("_motion.tsv"); }
fs::path SessionPaths::channels_tsv() const { return motion_dir() / tracked("_channels.tsv"); }
fs::path SessionPaths::channels_json() const { return motion_dir() / tracked("_channels.json"); }
fs::path SessionPaths::motion_json() const { return motion_dir() / tracked("_motion.json"); }
fs::path SessionPaths::events_tsv() const { return motion_dir() / (prefix() + "_events.tsv"); }
fs::path SessionPaths::events_json() const { return motion_dir() / (prefix() + "_events.json"); }
fs::path SessionPaths::sim_truth_json() const {
  return dataset / "derivatives" / "chaserig-sim" / ("sub-" + subject) / ("ses-" + session) /
         (prefix() + "_truth.json");
}

fs::path SessionPaths::raw_capture(const std::string& extension) const {
  return dataset / "sourcedata" / ("sub-" + subject) / ("ses-" + session) / "motion" /
         tracked("_raw." + extension);
}

void check_bids_label(const std::string& label, const std::string& what) {
  bool ok = !label.empty();
  for (char c : label) ok = ok && std::isalnum(static_cast<unsigned char>(c));
  if (!ok) {
    throw std::invalid_argument(what + " '" + label +
                                "' is not a BIDS label (letters and digits only)");
  }
}

std::string to_bids_label(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += c;
  }
  return out.empty() ? "unknown" : out;
}

bool is_motion_tsv(const fs::path& path) {
  const std::string name = path.filename().string();
  constexpr std::string_view suffix = "_motion.tsv";
  return name.size() > suffix.size() && name.ends_with(suffix);
}

SessionPaths paths_from_motion_tsv(const fs::path& motion_tsv) {
  static const std::regex pattern(
      R"(sub-([A-Za-z0-9]+)_ses-([A-Za-z0-9]+)_task-[A-Za-z0-9]+_tracksys-([A-Za-z0-9]+)(?:_run-([0-9]+))?_motion\.tsv)");
  std::smatch m;
  const std::string name = motion_tsv.filename().string();
  if (!std::regex_match(name, m, pattern)) {
    throw std::invalid_argument(motion_tsv.string() +
                                ": not a session motion file (expected "
                                "sub-ID_ses-ID_task-chase_tracksys-NAME[_run-N]_motion.tsv)");
  }
  SessionPaths p;
  p.subject = m[1];
  p.session = m[2];
  p.tracksys = m[3];
  if (m[4].matched) p.run = std::stoi(m[4]);
  // DATASET/sub-X/ses-Y/motion/file: the dataset is three folders up.
  const fs::path abs = fs::absolute(motion_tsv);
  p.dataset = abs.parent_path().parent_path().parent_path().parent_path();
  return p;
}

std::optional<SessionPaths> session_of_raw_capture(const fs::path& raw) {
  static const std::regex pattern(
      R"(sub-([A-Za-z0-9]+)_ses-([A-Za-z0-9]+)_task-[A-Za-z0-9]+_tracksys-([A-Za-z0-9]+)(?:_run-([0-9]+))?_raw(\.[A-Za-z0-9]+)+)");
  std::smatch m;
  const std::string name = raw.filename().string();
  if (!std::regex_match(name, m, pattern)) return std::nullopt;
  // DATASET/sourcedata/sub-X/ses-Y/motion/file: the dataset is four folders up.
  const fs::path abs = fs::absolute(raw);
  const fs::path sourcedata = abs.parent_path().parent_path().parent_path().parent_path();
  if (sourcedata.filename() != "sourcedata") return std::nullopt;
  SessionPaths p;
  p.subject = m[1];
  p.session = m[2];
  p.tracksys = m[3];
  if (m[4].matched) p.run = std::stoi(m[4]);
  p.dataset = sourcedata.parent_path();
  return p;
}

}  // namespace chaserig::acquisition
