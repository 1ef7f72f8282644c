// Reproducing a session for its report, and drawing and tabulating the comparison.
#include "experiments/report_reproduction.hpp"

#include <cmath>
#include <sstream>

#include "experiments/session_generate.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/core/sample_rate.hpp"
#include "fitting/preprocess.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

constexpr double kMm = 1000.0;

std::string number(double v, int significant) {
  std::ostringstream s;
  s.precision(significant);
  s << v;
  return s.str();
}

// The recording's nominal rate (its sidecar), else the mean rate of its samples' regular steps,
// else 240 Hz, the recorder's default.
double rate_of(const acquisition::MotionRecording& rec) {
  if (rec.sidecar.is_object() && rec.sidecar.contains("SamplingFrequency") &&
      rec.sidecar["SamplingFrequency"].is_number()) {
    const double hz = rec.sidecar["SamplingFrequency"].get<double>();
    if (hz > 0) return hz;
  }
  const double measured = mean_step_rate_hz(rec.latency_s);
  return measured > 0.0 ? measured : 240.0;
}

std::string path_rows(const SessionAnalysis& s, const TimeWindow& w) {
  std::ostringstream out;
  out.precision(7);
  for (std::size_t i = 0; i < s.recording.latency_s.size(); ++i) {
    const double t = s.recording.latency_s[i];
    if (t < w.from_s || t > w.to_s()) continue;
    if (!s.recording.valid.empty() && !s.recording.valid[i]) {
      out << '\n';
      continue;
    }
    out << s.recording.finger_m[i][0] * kMm << ' ' << s.recording.finger_m[i][1] * kMm << '\n';
  }
  return out.str();
}

std::string speed_rows(const SessionAnalysis& s, const TimeWindow& w) {
  fitting::RawTrajectory raw;
  raw.t_s = s.recording.latency_s;
  raw.position_m = s.recording.finger_m;
  raw.valid = s.recording.valid;
  std::ostringstream out;
  out.precision(7);
  for (const auto& seg : fitting::preprocess(raw).segments) {
    for (std::size_t i = 0; i < seg.size(); ++i) {
      const double t = seg.time_at(i);
      if (t >= w.from_s && t <= w.to_s()) out << t << ' ' << seg.speed_mps[i] << '\n';
    }
    out << '\n';
  }
  return out.str();
}

std::string target_rows(const SessionAnalysis& s, const TimeWindow& w) {
  std::ostringstream out;
  out.precision(7);
  int k = 0;
  for (const auto& e : s.events)
    if (e.onset_s >= w.from_s && e.onset_s <= w.to_s())
      out << e.x_m * kMm << ' ' << e.y_m * kMm << " \"T" << ++k << "\"\n";
  return out.str();
}

}  // namespace

Reproduction reproduce_session(const SessionAnalysis& recorded, const fitting::ModelFit& model,
                               const fs::path& dir, std::uint64_t seed) {
  Reproduction r;
  r.seed = seed;
  r.model_json = dir / "model.json";
  nlohmann::json model_file = fitting::model_fit_to_json(model);
  model_file["sources"] = nlohmann::json::array({recorded.motion_tsv.string()});
  write_json_atomically(r.model_json, model_file);

  GenerateRequest g;
  g.model_json = r.model_json;
  g.events_tsv = recorded.recording.paths.events_tsv();
  g.seed = seed;
  g.dataset = dir / "reproduced";
  g.subject = recorded.subject;
  g.session = recorded.session;
  g.rate_hz = rate_of(recorded.recording);
  // The noise the fit estimated in the recording, so both are seen through the same sensor.
  const double noise_m = recorded.fit.value("position_noise_m", 0.0005);
  g.noise_mm = std::isfinite(noise_m) && noise_m > 0 ? noise_m * kMm : 0.5;
  const GenerateResult done = generate_session(g);
  r.motion_tsv = done.run.paths.motion_tsv();
  r.comparison = compare_sessions(recorded.motion_tsv, r.motion_tsv);
  return r;
}

GnuplotFigure reproduction_figure(const SessionAnalysis& recorded,
                                  const SessionAnalysis& reproduced, const TimeWindow& w) {
  GnuplotFigure f;
  f.name = "reproduction";
  f.width_px = 1200;
  f.height_px = 800;
  f.data = data_block("rep_path_a", path_rows(recorded, w)) +
           data_block("rep_path_b", path_rows(reproduced, w)) +
           data_block("rep_targets", target_rows(recorded, w)) +
           data_block("rep_speed_a", speed_rows(recorded, w)) +
           data_block("rep_speed_b", speed_rows(reproduced, w));
  std::ostringstream b;
  b << "set multiplot layout 2,2 title "
    << gnuplot_quoted(
           "recorded (left) and reproduced from its fitted model under the same targets (right), " +
           number(w.from_s, 4) + "-" + number(w.to_s(), 4) + " s")
    << "\n"
    << "set grid lc rgb '#dddddd'\nunset key\n"
    // Both paths on the same axes, so their extent compares.
    // (stats heeds the ranges set, so every one is taken before any is set.)
    << "stats $rep_speed_a using 2 nooutput prefix 'SA'\n"
    << "stats $rep_speed_b using 2 nooutput prefix 'SB'\n"
    << "stats $rep_path_a using 1:2 nooutput prefix 'A'\n"
    << "stats $rep_path_b using 1:2 nooutput prefix 'B'\n"
    << "xlo = (A_min_x < B_min_x ? A_min_x : B_min_x) - 30\n"
    << "xhi = (A_max_x > B_max_x ? A_max_x : B_max_x) + 30\n"
    << "ylo = (A_min_y < B_min_y ? A_min_y : B_min_y) - 30\n"
    << "yhi = (A_max_y > B_max_y ? A_max_y : B_max_y) + 30\n"
    << "set xrange [xlo:xhi]\nset yrange [ylo:yhi]\n"
    << "set xlabel 'x, screen (mm)'\nset ylabel 'y, screen (mm)'\n";
  for (const char* side : {"a", "b"}) {
    b << "set title " << (side[0] == 'a' ? "'recorded path'" : "'reproduced path'") << "\n"
      << "plot $rep_path_" << side << " using 1:2 with lines lw 2 lc rgb "
      << (side[0] == 'a' ? "'black'" : "'#1f77b4'")
      << ", $rep_targets using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728', "
         "$rep_targets using 1:2:3 with labels offset 1.2,0.9 tc rgb '#d62728'\n";
  }
  b << "set xrange [" << w.from_s << ":" << w.to_s()
    << "]\nset yrange [0:1.05 * (SA_max > SB_max ? SA_max : SB_max)]\n"
    << "set xlabel 'time (s)'\nset ylabel 'tangential speed (m/s)'\n";
  for (const char* side : {"a", "b"}) {
    b << "set title " << (side[0] == 'a' ? "'recorded speed'" : "'reproduced speed'") << "\n"
      << "plot $rep_speed_" << side << " using 1:2 with lines lw 2 lc rgb "
      << (side[0] == 'a' ? "'black'" : "'#1f77b4'") << "\n";
  }
  b << "unset multiplot\n";
  f.body = b.str();
  return f;
}

std::vector<std::vector<std::string>> comparison_rows(const SessionComparison& c) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : c.features) {
    rows.push_back({f.name, number(f.ks.statistic, 3), number(f.ks.p_value, 3),
                    std::to_string(f.ks.n_a), std::to_string(f.ks.n_b), number(f.median_a, 4),
                    number(f.median_b, 4), f.unit});
  }
  if (c.path) {
    rows.push_back({"path distance (same targets)", "", "", std::to_string(c.path->samples), "",
                    "mean " + number(c.path->mean_mm, 3), "p95 " + number(c.path->p95_mm, 3),
                    "mm"});
  } else {
    rows.push_back({"path distance", c.path_note, "", "", "", "", "", ""});
  }
  return rows;
}

}  // namespace chaserig::experiments
