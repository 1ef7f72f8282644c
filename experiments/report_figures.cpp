// Each figure's data blocks (from the session, its fit and its features) and plot commands.
// Lengths are drawn in millimetres and times in seconds (reaction times in milliseconds).
#include "experiments/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fitting/core/statistics.hpp"
#include "fitting/decompose.hpp"
#include "fitting/min_jerk.hpp"
#include "fitting/preprocess.hpp"

namespace chaserig::experiments {

namespace {

constexpr double kMm = 1000.0;

std::ostringstream rows() {
  std::ostringstream s;
  s.precision(7);
  return s;
}

bool overlaps(const TimeWindow& w, double from_s, double to_s) {
  return to_s >= w.from_s && from_s <= w.to_s();
}

fitting::RawTrajectory raw_of(const acquisition::MotionRecording& rec) {
  fitting::RawTrajectory raw;
  raw.t_s = rec.latency_s;
  raw.position_m = rec.finger_m;
  raw.valid = rec.valid;
  return raw;
}

// The submovements that run in the window, in onset order, and the targets shown in it.
std::vector<const fitting::Submovement*> subs_in(const SessionAnalysis& s, const TimeWindow& w) {
  std::vector<const fitting::Submovement*> out;
  for (const auto& m : s.input.submovements)
    if (overlaps(w, m.onset_s, m.end_s()) && m.end_s() <= w.to_s()) out.push_back(&m);
  return out;
}
std::vector<const acquisition::TargetEvent*> events_in(const SessionAnalysis& s,
                                                       const TimeWindow& w) {
  std::vector<const acquisition::TargetEvent*> out;
  for (const auto& e : s.events)
    if (e.onset_s >= w.from_s && e.onset_s <= w.to_s()) out.push_back(&e);
  return out;
}

std::string xrange(const TimeWindow& w) {
  std::ostringstream s;
  s << "set xrange [" << w.from_s << ":" << w.to_s() << "]\n";
  return s.str();
}

const char* kCommon =
    "set grid lc rgb '#dddddd'\n"
    "set border lw 1\n"
    "set key top right box opaque\n";

}  // namespace

GnuplotFigure speed_figure(const SessionAnalysis& s, const TimeWindow& w) {
  GnuplotFigure f;
  f.name = "speed";
  auto measured = rows(), pulses = rows(), sum = rows();
  const auto pre = fitting::preprocess(raw_of(s.recording));
  for (const auto& seg : pre.segments) {
    for (std::size_t i = 0; i < seg.size(); ++i) {
      const double t = seg.time_at(i);
      if (t < w.from_s || t > w.to_s()) continue;
      measured << t << ' ' << seg.speed_mps[i] << '\n';
      sum << t << ' ' << norm(fitting::submovement_velocity(s.input.submovements, t)) << '\n';
    }
    measured << '\n';
    sum << '\n';
  }
  int k = 0;
  for (const auto* m : subs_in(s, w)) {
    for (int i = 0; i <= 60; ++i) {
      const double t = m->onset_s + m->duration_s * i / 60.0;
      pulses << t << ' ' << fitting::min_jerk_speed(t, m->onset_s, m->duration_s, m->amplitude_m)
             << ' ' << 1 + k % 8 << '\n';
    }
    pulses << '\n';
    ++k;
  }
  f.data = data_block("speed_measured", measured.str()) + data_block("speed_pulses", pulses.str()) +
           data_block("speed_sum", sum.str());
  f.body = std::string(kCommon) + xrange(w) +
           "set xlabel 'time (s)'\nset ylabel 'tangential speed (m/s)'\nset yrange [0:*]\n"
           "set key outside bottom center horizontal\n"
           "plot $speed_measured using 1:2 with lines lw 4 lc rgb '#b0b0b0' title 'recorded', \\\n"
           "     $speed_pulses using 1:2:3 with lines lw 1.5 lc variable title 'fitted "
           "submovements', \\\n"
           "     $speed_sum using 1:2 with lines lw 1.5 dt 2 lc rgb 'black' title 'sum of the "
           "submovements'\n";
  return f;
}

GnuplotFigure path_figure(const SessionAnalysis& s, const TimeWindow& w) {
  GnuplotFigure f;
  f.name = "path";
  f.height_px = 560;
  auto path = rows(), targets = rows(), fitted = rows();
  bool gap = false;
  for (std::size_t i = 0; i < s.recording.latency_s.size(); ++i) {
    const double t = s.recording.latency_s[i];
    if (t < w.from_s || t > w.to_s()) continue;
    if (!s.recording.valid.empty() && !s.recording.valid[i]) {
      if (!gap) path << '\n';
      gap = true;
      continue;
    }
    gap = false;
    path << s.recording.finger_m[i][0] * kMm << ' ' << s.recording.finger_m[i][1] * kMm << '\n';
  }
  int k = 0;
  for (const auto* e : events_in(s, w))
    targets << e->x_m * kMm << ' ' << e->y_m * kMm << " \"T" << ++k << "\"\n";
  k = 0;
  for (const auto* m : subs_in(s, w)) {
    const auto end = m->end_m();
    fitted << end[0] * kMm << ' ' << end[1] * kMm << " \"F" << ++k << "\"\n";
  }
  f.data = data_block("path_xy", path.str()) + data_block("path_targets", targets.str()) +
           data_block("path_fitted", fitted.str());
  f.body = std::string(kCommon) +
           "set size ratio -1\nset xlabel 'x, screen (mm)'\nset ylabel 'y, screen (mm)'\n"
           "set key outside right top\n"
           "plot $path_xy using 1:2 with lines lw 2 lc rgb 'black' title 'recorded path', \\\n"
           "     $path_targets using 1:2 with points pt 5 ps 1.6 lc rgb '#d62728' title 'targets "
           "T', \\\n"
           "     $path_targets using 1:2:3 with labels offset 1.2,0.9 tc rgb '#d62728' notitle, "
           "\\\n"
           "     $path_fitted using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'reach "
           "targets F', \\\n"
           "     $path_fitted using 1:2:3 with labels offset -1.2,-0.9 tc rgb '#1f77b4' "
           "notitle\n";
  return f;
}

GnuplotFigure timing_figure(const SessionAnalysis& s, const TimeWindow& w) {
  GnuplotFigure f;
  f.name = "timing";
  f.height_px = 320;
  auto shown = rows(), reaches = rows(), links = rows();
  const auto events = events_in(s, w);
  int k = 0;
  for (const auto* e : events)
    shown << e->onset_s << " 1 " << e->duration_s << " 0 \"T" << ++k << "\"\n";
  k = 0;
  for (const auto* m : subs_in(s, w)) {
    // Overlapping reaches are staggered so each bar stays visible.
    const double y = -0.12 * (k % 3);
    reaches << m->onset_s << ' ' << y << ' ' << m->duration_s << " 0 \"F" << ++k << "\" "
            << m->end_s() << '\n';
    if (!m->stimulus) continue;
    for (const auto* e : events)
      if (e->index == *m->stimulus)
        links << e->onset_s << " 0.97 " << m->onset_s - e->onset_s << ' ' << y - 0.97 + 0.03
              << '\n';
  }
  f.data = data_block("timing_shown", shown.str()) + data_block("timing_reaches", reaches.str()) +
           data_block("timing_links", links.str());
  f.body = std::string(kCommon) + xrange(w) +
           "set xlabel 'time (s)'\nset yrange [-0.55:1.35]\n"
           "set ytics ('reaches to F' 0, 'targets T' 1)\nset grid noytics\nunset key\n"
           "plot $timing_shown using 1:2:3:4 with vectors nohead lw 6 lc rgb '#f2a0a0' title "
           "'target shown', \\\n"
           "     $timing_shown using 1:2 with points pt 5 ps 1 lc rgb '#d62728' title 'target "
           "onset', \\\n"
           "     $timing_shown using 1:($2+0.18):5 with labels tc rgb '#d62728' notitle, \\\n"
           "     $timing_reaches using 1:2:3:4 with vectors nohead lw 5 lc rgb '#9ecae1' title "
           "'submovement', \\\n"
           "     $timing_reaches using 6:2 with points pt 7 ps 1 lc rgb '#1f77b4' title 'reach "
           "end F', \\\n"
           "     $timing_reaches using 6:($2-0.16):5 with labels tc rgb '#1f77b4' notitle, \\\n"
           "     $timing_links using 1:2:3:4 with vectors head size screen 0.008,25 filled dt 3 lc "
           "rgb '#555555' "
           "title 'reaction (target to its reach)'\n";
  return f;
}

GnuplotFigure reaction_time_figure(const fitting::SubjectFeatures& feat,
                                   const fitting::ModelFit& model) {
  GnuplotFigure f;
  f.name = "reaction_time";
  constexpr double kBinMs = 20.0;
  std::vector<int> counts;
  for (const double rt : feat.reaction_times_s) {
    const auto bin = static_cast<std::size_t>(std::max(0.0, rt * kMm / kBinMs));
    if (bin >= counts.size()) counts.resize(bin + 1, 0);
    ++counts[bin];
  }
  auto hist = rows();
  for (std::size_t b = 0; b < counts.size(); ++b)
    hist << (static_cast<double>(b) + 0.5) * kBinMs << ' ' << counts[b] << '\n';
  std::ostringstream body;
  const double t_ms = model.params.t_reaction_s * kMm;
  body << kCommon << "set xlabel 'reaction time (ms)'\nset ylabel 'targets reached'\n"
       << "set yrange [0:*]\nset xrange [0:*]\nset boxwidth " << kBinMs * 0.9 << "\n"
       << "set style fill solid 0.6 border lc rgb '#333333'\n"
       << "set arrow from " << t_ms << ", graph 0 to " << t_ms
       << ", graph 1 nohead lw 2 dt 2 lc rgb '#d62728'\n"
       << "plot $rt_hist using 1:2 with boxes lc rgb '#1f77b4' title "
       << gnuplot_quoted(std::to_string(feat.reaction_times_s.size()) +
                         " reached targets, 20 ms bins")
       << ", \\\n     NaN with lines lw 2 dt 2 lc rgb '#d62728' title "
       << gnuplot_quoted("t_{reaction} (median) = " +
                         std::to_string(static_cast<int>(std::lround(t_ms))) + " ms")
       << "\n";
  f.data = data_block("rt_hist", hist.str());
  f.body = body.str();
  return f;
}

GnuplotFigure duration_figure(const fitting::SubjectFeatures& feat,
                              const fitting::ModelFit& model) {
  GnuplotFigure f;
  f.name = "duration_distance";
  auto primary = rows(), corrective = rows(), band = rows();
  double max_l = 0.0;
  for (const auto& r : feat.reaches) {
    (r.corrective ? corrective : primary) << r.distance_m * kMm << ' ' << r.duration_s << '\n';
    max_l = std::max(max_l, r.distance_m);
  }
  const auto& p = model.params;
  for (int i = 0; i <= 20; ++i) {
    const double l = max_l * 1.05 * i / 20.0;
    band << l * kMm << ' ' << p.reach_duration_s(l) - p.eps_reach_s << ' '
         << p.reach_duration_s(l) + p.eps_reach_s << ' ' << p.reach_duration_s(l) << '\n';
  }
  std::ostringstream line;
  line.precision(3);
  line << "T_{reach} = " << p.reach_a_s_per_m << " s/m l + " << p.reach_b_s << " s (R^2 "
       << model.reach_r2 << ")";
  std::ostringstream eps;
  eps.precision(3);
  eps << "band: ±ε_{reach} = " << p.eps_reach_s << " s";
  f.data = data_block("dur_primary", primary.str()) +
           data_block("dur_corrective", corrective.str()) + data_block("dur_band", band.str());
  f.body = std::string(kCommon) +
           "set xlabel 'reach distance l (mm)'\nset ylabel 'reach duration (s)'\n"
           "set xrange [0:*]\nset yrange [0:*]\nset key top left box opaque\n"
           "set style fill transparent solid 0.2 noborder\n"
           "plot $dur_band using 1:2:3 with filledcurves lc rgb '#1f77b4' title " +
           gnuplot_quoted(eps.str()) +
           ", \\\n"
           "     $dur_corrective using 1:2 with points pt 1 ps 0.8 lc rgb '#999999' title "
           "'corrective reaches (not in the fit)', \\\n"
           "     $dur_primary using 1:2 with points pt 7 ps 0.6 lc rgb '#1f77b4' title 'primary "
           "reaches', \\\n"
           "     $dur_band using 1:4 with lines lw 2.5 lc rgb '#d62728' title " +
           gnuplot_quoted(line.str()) + "\n";
  return f;
}

GnuplotFigure endpoint_figure(const fitting::SubjectFeatures& feat,
                              const fitting::ModelFit& model) {
  GnuplotFigure f;
  f.name = "endpoint_error";
  auto errors = rows(), bound = rows();
  double max_l = 0.0;
  for (const auto& r : feat.reaches) {
    errors << r.distance_m * kMm;
    for (int a = 0; a < 3; ++a) errors << ' ' << r.error_m[static_cast<std::size_t>(a)] * kMm;
    errors << '\n';
    max_l = std::max(max_l, r.distance_m);
  }
  const auto& p = model.params;
  std::ostringstream fit;
  fit.precision(3);
  fit << "±ε_{target}(l): h = " << p.eps_target_h << ", d = " << p.eps_target_d_m * kMm
      << " mm, c = " << p.eps_target_c_m * kMm << " mm";
  std::ostringstream plot;
  plot << kCommon
       << "set xlabel 'reach distance l (mm)'\nset ylabel 'endpoint error per axis (mm)'\n"
          "set xrange [0:*]\nset key top left box opaque\n"
          "plot $ep_err using 1:2 with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'x error', \\\n"
          "     $ep_err using 1:3 with points pt 9 ps 0.6 lc rgb '#2ca02c' title 'y error', \\\n";
  if (feat.error_axes > 2)
    plot << "     $ep_err using 1:4 with points pt 1 ps 0.6 lc rgb '#9467bd' title 'z error', "
            "\\\n";
  plot << "     $ep_bound using 1:2 with lines lw 2.5 lc rgb '#d62728' title "
       << gnuplot_quoted(fit.str())
       << ", \\\n     $ep_bound using 1:(-$2) with lines lw 2.5 lc rgb '#d62728' notitle\n";
  // h l up to d, then the step to c, so the bound is vertical at d.
  bound << 0.0 << ' ' << 0.0 << '\n'
        << p.eps_target_d_m * kMm << ' ' << p.eps_target_h * p.eps_target_d_m * kMm << '\n'
        << p.eps_target_d_m * kMm << ' ' << p.eps_target_c_m * kMm << '\n'
        << std::max(max_l, p.eps_target_d_m) * 1.05 * kMm << ' ' << p.eps_target_c_m * kMm << '\n';
  f.data = data_block("ep_err", errors.str()) + data_block("ep_bound", bound.str());
  f.body = plot.str();
  return f;
}

GnuplotFigure parameter_spread_figure(const std::vector<SubjectModel>& subjects) {
  GnuplotFigure f;
  f.name = "parameter_spread";
  f.width_px = 1200;
  f.height_px = 420;
  struct Param {
    const char* label;
    double (*value)(const fitting::ModelParams&);
  };
  const Param params[] = {
      {"t_{reaction} (ms)", [](const fitting::ModelParams& p) { return p.t_reaction_s * kMm; }},
      {"a (s/m)", [](const fitting::ModelParams& p) { return p.reach_a_s_per_m; }},
      {"b (s)", [](const fitting::ModelParams& p) { return p.reach_b_s; }},
      {"ε_{reach} (s)", [](const fitting::ModelParams& p) { return p.eps_reach_s; }},
      {"h", [](const fitting::ModelParams& p) { return p.eps_target_h; }},
      {"c (mm)", [](const fitting::ModelParams& p) { return p.eps_target_c_m * kMm; }},
      {"d (mm)", [](const fitting::ModelParams& p) { return p.eps_target_d_m * kMm; }},
  };
  auto values = rows();
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    // Spread sideways by subject so equal values stay apart.
    const double x = subjects.size() == 1 ? 0.0
                                          : -0.3 + 0.6 * static_cast<double>(i) /
                                                       static_cast<double>(subjects.size() - 1);
    values << x;
    for (const auto& p : params) values << ' ' << p.value(subjects[i].model.params);
    values << " \"" << subjects[i].subject << "\"\n";
  }
  std::ostringstream body;
  body << "set multiplot layout 1,7 title 'model parameters across " << subjects.size()
       << " subjects (one point per subject, bar: median)'\n"
       << "set grid ytics lc rgb '#dddddd'\nunset xtics\nset xrange [-0.6:0.6]\nunset key\n"
       << "set lmargin 9\nset rmargin 1\n";
  for (std::size_t k = 0; k < std::size(params); ++k) {
    std::vector<double> v;
    for (const auto& s : subjects) v.push_back(params[k].value(s.model.params));
    const double med = median(v);
    body << "set ylabel " << gnuplot_quoted(params[k].label) << " offset 1,0\n"
         << "set arrow 1 from -0.45," << med << " to 0.45," << med
         << " nohead lw 2 lc rgb '#d62728'\n"
         << "plot $spread using 1:" << k + 2 << " with points pt 7 ps 1.2 lc rgb '#1f77b4'\n";
  }
  body << "unset multiplot\n";
  f.data = data_block("spread", values.str());
  f.body = body.str();
  return f;
}

}  // namespace chaserig::experiments
