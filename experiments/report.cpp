// Building a report: the session's or dataset's analysis, its figures drawn by gnuplot, the page,
// all in a hidden folder beside the destination that is renamed into place only when complete.
#include "experiments/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <exception>
#include <map>
#include <optional>
#include <sstream>

#include "experiments/report_html.hpp"
#include "experiments/report_reproduction.hpp"
#include "experiments/session_fit.hpp"
#include "experiments/session_input.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/parallel_for.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

struct Built {
  HtmlPage page;
  std::vector<GnuplotFigure> figures;
};

std::vector<std::vector<std::string>> parameter_rows(const fitting::ModelFit& m) {
  const auto& p = m.params;
  return {
      {"t_reaction", fixed(p.t_reaction_s * 1000, 1), "ms", "median reaction time"},
      {"a", fixed(p.reach_a_s_per_m, 4), "s/m", "T_reach = a l + b"},
      {"b", fixed(p.reach_b_s, 4), "s", "R^2 " + fixed(m.reach_r2, 3)},
      {"eps_reach", fixed(p.eps_reach_s, 4), "s", "duration jitter, +- uniform"},
      {"h", fixed(p.eps_target_h, 3), "", "eps_target = h l for l <= d"},
      {"c", fixed(p.eps_target_c_m * 1000, 2), "mm", "eps_target = c beyond d"},
      {"d", fixed(p.eps_target_d_m * 1000, 2), "mm",
       m.eps_target_piecewise ? "fitted" : "not placed: too few near reaches"},
      {"correction_threshold", fixed(p.correction_threshold_m * 1000, 2), "mm",
       "a reach ending farther gets a correction"},
      {"reaches", std::to_string(m.n_primary_reaches), "",
       std::to_string(m.n_corrective) + " corrective, " + std::to_string(m.n_reach_outliers) +
           " outliers"},
  };
}

void add_feature_figures(Built& b, const fitting::SubjectFeatures& features,
                         const fitting::ModelFit& model) {
  b.figures.push_back(reaction_time_figure(features, model));
  b.page.figures.push_back({"reaction_time", "Reaction times",
                            "From each target's onset to the onset of the first reach that "
                            "serves it; the dashed line is the model's t_reaction (the median)."});
  b.figures.push_back(duration_figure(features, model));
  b.page.figures.push_back({"duration_distance", "Reach duration against distance",
                            "Primary reaches (one per reached target) with the fitted "
                            "T_reach(l) = a l + b and its band of +-eps_reach; corrective "
                            "reaches are shown but not fitted."});
  b.figures.push_back(endpoint_figure(features, model));
  b.page.figures.push_back({"endpoint_error", "Endpoint error against distance",
                            "Each reach's end minus its target, per axis, with the fitted "
                            "bound +-eps_target(l): h l up to d, c beyond."});
}

void add_reproduction(Built& b, const SessionAnalysis& a, const fitting::ModelFit& model,
                      const TimeWindow& w, const fs::path& dir, std::uint64_t seed) {
  const Reproduction r = reproduce_session(a, model, dir, seed);
  SessionAnalysis reproduced;
  reproduced.recording = acquisition::read_motion(r.motion_tsv);
  b.figures.push_back(reproduction_figure(a, reproduced, w));
  b.page.figures.push_back(
      {"reproduction", "Recorded against reproduced",
       "The session's own fitted model (model.json) run as the simulated subject under the "
       "recorded targets (seed " +
           std::to_string(seed) +
           "; the session is in reproduced/), beside the recording. "
           "The table below compares them (chaserig compare)."});
  b.page.tables.push_back(
      {"Recorded (A) against reproduced (B): two-sample Kolmogorov-Smirnov per feature",
       {"feature", "KS D", "p", "n A", "n B", "median A", "median B", "unit"},
       comparison_rows(r.comparison)});
}

Built session_report(const fs::path& input, const ReportOptions& options, const fs::path& staging) {
  const fs::path motion = resolve_motion_tsv(input);
  const SessionAnalysis a = analyse_session(motion);
  const fitting::ModelFit model = model_of({&a}, motion.string());

  TimeWindow w;
  w.from_s = options.from_s.value_or(a.events.front().onset_s);
  w.length_s = options.length_s;

  Built b;
  b.page.title = "ChaseRig report: " + a.label();
  b.page.facts.push_back("Session: " + motion.string());
  b.page.facts.push_back(
      a.fit_json.empty()
          ? std::string("Fit: fitted for this report (no FIT_JSON yet; chaserig fit writes one)")
          : "Fit: " + a.fit_json.string());
  b.page.facts.push_back("Method " + a.fit.value("method", std::string("?")) + ", E_normalized " +
                         fixed(a.fit.value("e_normalized", 0.0), 5) + "; " +
                         std::to_string(a.input.submovements.size()) + " submovements, " +
                         std::to_string(a.features.n_reached) + " of " +
                         std::to_string(a.features.n_stimuli) + " targets reached.");
  b.page.facts.push_back("Figures 3 and 4 show " + fixed(w.from_s, 2) + "-" + fixed(w.to_s(), 2) +
                         " s (report --from S --length S).");

  b.figures.push_back(speed_figure(a, w));
  b.page.figures.push_back({"speed", "Speed and its submovements (the paper's Figure 3)",
                            "The recorded tangential speed (low-passed at 10 Hz), every fitted "
                            "minimum-jerk submovement's speed pulse, and the speed of their "
                            "superposed velocities."});
  b.figures.push_back(path_figure(a, w));
  b.page.figures.push_back({"path", "Path in the screen plane (the paper's Figure 4, top)",
                            "The fingertip's path, the targets shown T1.. and the fitted reach "
                            "targets F1.. (each submovement's end), numbered in time order."});
  b.figures.push_back(timing_figure(a, w));
  b.page.figures.push_back({"timing",
                            "Timing of targets and reaches (the paper's Figure 4, bottom)",
                            "When each target T was shown, when each submovement ran to its F, "
                            "and which target each serves (arrows: reaction time)."});
  add_feature_figures(b, a.features, model);
  if (options.reproduce) add_reproduction(b, a, model, w, staging, options.seed);

  b.page.tables.push_back(
      {"Model parameters", {"parameter", "value", "unit", "note"}, parameter_rows(model)});
  for (const auto& w_text : a.fit.value("warnings", nlohmann::json::array()))
    if (w_text.is_string()) b.page.warnings.push_back(w_text.get<std::string>());
  b.page.warnings.insert(b.page.warnings.end(), model.warnings.begin(), model.warnings.end());
  return b;
}

Built dataset_report(const fs::path& dataset, const ReportOptions& options) {
  const auto motions = dataset_motion_files(dataset);
  if (motions.empty()) throw InputError(dataset.string() + ": no sessions (_motion.tsv) in it");
  Built b;
  // Sessions without an up-to-date FIT_JSON are fitted here, on every core; the order of the
  // sessions (and of their warnings) stays the dataset's.
  std::vector<std::optional<SessionAnalysis>> analysed(motions.size());
  std::vector<std::exception_ptr> errors(motions.size());
  if (options.progress) options.progress->start(motions.size());
  parallel_for(motions.size(), 0, [&](std::size_t i) {
    try {
      analysed[i] = analyse_session(motions[i]);
    } catch (...) {
      errors[i] = std::current_exception();
    }
    if (options.progress) options.progress->advance();
  });
  if (options.progress) options.progress->finish();
  std::vector<SessionAnalysis> sessions;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    if (analysed[i]) {
      sessions.push_back(std::move(*analysed[i]));
      continue;
    }
    try {
      std::rethrow_exception(errors[i]);
    } catch (const InputError& e) {
      b.page.warnings.push_back(std::string("left out: ") + e.what());
    }
  }

  std::map<std::string, std::vector<const SessionAnalysis*>> by_subject;
  for (const auto& s : sessions) by_subject[s.subject].push_back(&s);
  std::vector<SubjectModel> subjects;
  for (const auto& [subject, list] : by_subject) {
    try {
      subjects.push_back({subject, static_cast<int>(list.size()),
                          model_of(list, dataset.string() + ": sub-" + subject)});
    } catch (const InputError& e) {
      b.page.warnings.push_back(std::string("left out: ") + e.what());
    }
  }
  if (subjects.empty()) {
    throw InputError(
        dataset.string() + ": no subject could be fitted" +
        (b.page.warnings.empty() ? std::string() : " (" + b.page.warnings.front() + ")"));
  }

  b.page.title =
      "ChaseRig report: dataset " + fs::absolute(dataset).lexically_normal().filename().string();
  b.page.facts.push_back("Dataset: " + dataset.string());
  b.page.facts.push_back(std::to_string(subjects.size()) + " subjects, " +
                         std::to_string(sessions.size()) + " of " + std::to_string(motions.size()) +
                         " sessions used.");
  b.figures.push_back(parameter_spread_figure(subjects));
  b.page.figures.push_back({"parameter_spread", "Model parameters across subjects",
                            "Each subject's fitted parameters (all of its sessions pooled), one "
                            "panel per parameter; the bar is the median over subjects."});

  HtmlTable table{"Subjects",
                  {"subject", "sessions", "submovements", "targets reached", "t_reaction (ms)",
                   "a (s/m)", "b (s)", "R^2", "eps_reach (s)", "h", "c (mm)", "d (mm)"},
                  {}};
  for (const auto& s : subjects) {
    const auto& p = s.model.params;
    table.rows.push_back(
        {"sub-" + s.subject, std::to_string(s.n_sessions), std::to_string(s.model.n_submovements),
         std::to_string(s.model.n_reached) + " / " + std::to_string(s.model.n_stimuli),
         fixed(p.t_reaction_s * 1000, 1), fixed(p.reach_a_s_per_m, 4), fixed(p.reach_b_s, 4),
         fixed(s.model.reach_r2, 3), fixed(p.eps_reach_s, 4), fixed(p.eps_target_h, 3),
         fixed(p.eps_target_c_m * 1000, 2), fixed(p.eps_target_d_m * 1000, 2)});
  }
  b.page.tables.push_back(std::move(table));
  HtmlTable list{"Sessions", {"session", "submovements", "targets", "E_normalized", "fit"}, {}};
  for (const auto& s : sessions) {
    list.rows.push_back({s.label(), std::to_string(s.input.submovements.size()),
                         std::to_string(s.events.size()),
                         fixed(s.fit.value("e_normalized", 0.0), 5),
                         s.fit_json.empty() ? std::string("fitted now") : s.fit_json.string()});
  }
  b.page.tables.push_back(std::move(list));
  return b;
}

fs::path staging_name(const fs::path& out_dir) {
  std::string name = ".";
  name += out_dir.filename().string();
  name += ".partial-";
  name += std::to_string(::getpid());
  return out_dir.parent_path() / name;
}

// A hidden folder beside `out_dir`, removed again unless release() is called.
class StagingDir {
 public:
  explicit StagingDir(const fs::path& out_dir) : path_(staging_name(out_dir)) {
    fs::remove_all(path_);
    std::error_code ec;
    fs::create_directories(path_, ec);
    if (ec) throw OutputError(path_.string() + ": cannot create: " + ec.message());
  }
  ~StagingDir() {
    std::error_code ec;
    if (!released_) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

// Moves the finished report into place; an earlier report there is replaced.
void publish(const fs::path& staged, const fs::path& out_dir) {
  std::error_code ec;
  if (!fs::exists(out_dir)) {
    fs::rename(staged, out_dir, ec);
    if (ec) throw OutputError(out_dir.string() + ": cannot write the report: " + ec.message());
    return;
  }
  fs::path old = staged;
  old += ".old";
  fs::rename(out_dir, old, ec);
  if (!ec) fs::rename(staged, out_dir, ec);
  if (ec) throw OutputError(out_dir.string() + ": cannot replace the report: " + ec.message());
  fs::remove_all(old, ec);
}

}  // namespace

bool is_dataset_folder(const fs::path& input) {
  return fs::is_directory(input) && motion_files_of_folder(input).empty();
}

ReportResult write_report(const fs::path& input, const fs::path& out_dir,
                          const ReportOptions& options) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  const fs::path target = out.filename().empty() ? out.parent_path() : out;
  if (fs::exists(target) && (!fs::is_directory(target) ||
                             (!fs::is_empty(target) && !fs::exists(target / "index.html")))) {
    throw OutputError(target.string() +
                      ": exists and is not a report (no index.html): choose another --out");
  }
  require_gnuplot();
  {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw OutputError(target.parent_path().string() + ": cannot create: " + ec.message());
  }
  StagingDir staging(target);
  Built b = is_dataset_folder(input) ? dataset_report(input, options)
                                     : session_report(input, options, staging.path());
  render_figures(b.figures, staging.path());
  write_file_atomically(staging.path() / "index.html", render_html(b.page, staging.path()));
  publish(staging.path(), target);
  staging.release();

  ReportResult r;
  r.index_html = target / "index.html";
  for (const auto& f : b.figures) r.figures.push_back(f.name);
  r.warnings = b.page.warnings;
  return r;
}

}  // namespace chaserig::experiments
