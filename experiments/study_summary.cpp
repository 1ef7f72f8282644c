// The session summary and the subject's model, through the same fit code as `chaserig fit` and
// `chaserig model fit`.
#include "experiments/study_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <utility>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"
#include "experiments/session_fit.hpp"
#include "experiments/study_dataset.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/statistics.hpp"

namespace chaserig::experiments {

namespace acq = acquisition;
namespace fs = std::filesystem;

namespace {

struct RunFacts {
  fs::path motion, fit;
  int run = 0;
  std::string block;
  bool practice = false, finished = false;
};

std::vector<RunFacts> runs_of(const fs::path& session_dir) {
  std::vector<RunFacts> runs;
  const fs::path motion_dir = session_dir / "motion";
  if (!fs::is_directory(motion_dir)) return runs;
  for (const auto& e : fs::directory_iterator(motion_dir)) {
    if (!acq::is_motion_tsv(e.path())) continue;
    const auto p = acq::paths_from_motion_tsv(e.path());
    if (!p.run || !fs::exists(p.events_json())) continue;
    const auto rig = read_json_file(p.events_json())["ChaseRig"];
    RunFacts f;
    f.motion = e.path();
    f.run = *p.run;
    if (rig.contains("Block")) {
      f.block = rig["Block"].value("Name", "");
      f.practice = rig["Block"].value("Practice", false);
    }
    f.finished = !rig.contains("Interruption") && run_finished(rig.value("StopReason", ""));
    runs.push_back(f);
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.run < b.run; });
  return runs;
}

void print_model_line(const char* what, const std::vector<fs::path>& fits, std::ostream& out,
                      const std::optional<fs::path>& write_to) {
  if (fits.empty()) {
    out << what << "no finished task run to fit\n";
    return;
  }
  try {
    const auto model = fit_model_files(fits);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "T_reach = %.3f s/m * l + %.3f s, R2 %.3f; t_reaction %.3f s; %d submovements",
                  model.params.reach_a_s_per_m, model.params.reach_b_s, model.reach_r2,
                  model.params.t_reaction_s, model.n_submovements);
    out << what << buf << " (" << fits.size() << " runs)\n";
    if (write_to) {
      fs::create_directories(write_to->parent_path());
      write_json_atomically(*write_to, fitting::model_fit_to_json(model));
      out << "            " << write_to->string() << "\n";
    }
  } catch (const std::exception& e) {
    out << what << "not fitted: " << e.what() << "\n";
  }
}

}  // namespace

fs::path subject_model_path(const fs::path& dataset, const std::string& subject) {
  return dataset / "derivatives" / "chaserig-fit" / ("sub-" + subject) /
         ("sub-" + subject + "_task-" + acq::kTaskLabel + "_model.json");
}

void summarize_session(const fs::path& dataset, const std::string& subject,
                       const std::string& session, std::ostream& out) {
  const fs::path dir = dataset / ("sub-" + subject) / ("ses-" + session);
  std::vector<RunFacts> runs = runs_of(dir);
  out << "\nsummary   sub-" << subject << "/ses-" << session << "\n";
  out << "run  block            samples  dropped  lost %  submov  RT ms  note\n";
  std::vector<fs::path> session_fits;
  for (auto& r : runs) {
    const auto rig = read_json_file(acq::paths_from_motion_tsv(r.motion).events_json())["ChaseRig"];
    const auto samples = rig.value("Samples", std::size_t{0});
    const auto invalid = rig.value("InvalidSamples", std::size_t{0});
    std::string note = r.practice ? "practice" : "";
    if (!r.finished) note += note.empty() ? "not finished" : ", not finished";
    std::size_t submovements = 0;
    double rt_ms = 0.0;
    try {
      FitRequest fr;
      fr.motion_tsv = r.motion;
      const auto fit = fit_session(fr);
      r.fit = write_fit_derivative(r.motion, fit);
      submovements = fit["submovements"].size();
      std::vector<double> rts;
      for (const auto& s : fit["stimuli"]) {
        if (s["reaction_time"].is_number()) rts.push_back(s["reaction_time"].get<double>());
      }
      rt_ms = rts.empty() ? 0.0 : 1000.0 * median(std::move(rts));
      if (!r.practice && r.finished) session_fits.push_back(r.fit);
    } catch (const std::exception& e) {
      note += note.empty() ? "" : "; ";
      note += "not fitted: ";
      note += e.what();
    }
    char buf[160];
    std::snprintf(
        buf, sizeof buf, "%-4d %-16s %7zu  %7llu  %6.1f  %6zu  %5.0f  ", r.run,
        r.block.substr(0, 16).c_str(), samples,
        static_cast<unsigned long long>(rig.value("DroppedSamples", 0ULL)),
        samples ? 100.0 * static_cast<double>(invalid) / static_cast<double>(samples) : 0.0,
        submovements, rt_ms);
    out << buf << note << "\n";
  }
  print_model_line("session   ", session_fits, out, std::nullopt);
  // Every finished, non-practice run of the subject, across their sessions.
  std::vector<fs::path> subject_fits;
  for (const auto& ses : subject_sessions(dataset, subject)) {
    for (const auto& r : runs_of(dataset / ("sub-" + subject) / ("ses-" + ses))) {
      if (r.practice || !r.finished) continue;
      const fs::path fit = fit_json_path(r.motion);
      if (fs::exists(fit)) subject_fits.push_back(fit);
    }
  }
  print_model_line("subject   ", subject_fits, out, subject_model_path(dataset, subject));
}

}  // namespace chaserig::experiments
