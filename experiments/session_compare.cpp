// Two sessions' feature distributions and paths set side by side.
#include "experiments/session_compare.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/session_input.hpp"
#include "fitting/chasing_features.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/statistics.hpp"
#include "fitting/fit_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;
namespace acq = acquisition;

namespace {

bool same_schedule(const std::vector<acq::TargetEvent>& a, const std::vector<acq::TargetEvent>& b) {
  if (a.size() != b.size() || a.empty()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i].onset_s - b[i].onset_s) > kSameOnset_s) return false;
    if (std::hypot(a[i].x_m - b[i].x_m, a[i].y_m - b[i].y_m) > kSamePosition_m) return false;
  }
  return true;
}

std::optional<PathDistance> path_distance(const acq::MotionRecording& a,
                                          const acq::MotionRecording& b) {
  std::vector<double> d_mm;
  std::size_t j = 0;  // b's sample at or after the current time
  for (std::size_t i = 0; i < a.latency_s.size(); ++i) {
    if (!a.valid[i]) continue;
    const double t = a.latency_s[i];
    while (j < b.latency_s.size() && b.latency_s[j] < t) ++j;
    if (j >= b.latency_s.size()) break;
    std::array<double, 3> pb = b.finger_m[j];
    if (b.latency_s[j] > t) {
      if (j == 0 || !b.valid[j - 1]) continue;
      const double w = (t - b.latency_s[j - 1]) / (b.latency_s[j] - b.latency_s[j - 1]);
      for (int k = 0; k < 3; ++k) pb[k] = b.finger_m[j - 1][k] + w * (pb[k] - b.finger_m[j - 1][k]);
    }
    if (!b.valid[j]) continue;
    const auto& pa = a.finger_m[i];
    d_mm.push_back(1e3 *
                   std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                             (pa[2] - pb[2]) * (pa[2] - pb[2])));
  }
  if (d_mm.empty()) return std::nullopt;
  PathDistance p;
  double sum = 0.0;
  for (double d : d_mm) sum += d;
  p.mean_mm = sum / static_cast<double>(d_mm.size());
  p.samples = static_cast<int>(d_mm.size());
  p.p95_mm = percentile(std::move(d_mm), 95.0);
  return p;
}

std::vector<fitting::FeatureSample> features_of(const fs::path& motion) {
  const nlohmann::json fit = fit_of_session(motion);
  return fitting::chasing_features(fitting::session_from_fit_json(fit, motion.string()));
}

}  // namespace

SessionComparison compare_sessions(const fs::path& session_a, const fs::path& session_b) {
  SessionComparison c;
  c.motion_a = resolve_motion_tsv(session_a);
  c.motion_b = resolve_motion_tsv(session_b);
  const auto fa = features_of(c.motion_a);
  const auto fb = features_of(c.motion_b);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    for (const auto& [f, motion] :
         {std::pair{&fa[i], &c.motion_a}, std::pair{&fb[i], &c.motion_b}}) {
      if (f->values.empty()) {
        throw InputError(motion->string() + ": no " + f->name +
                         " samples (no target was reached): too short to compare");
      }
    }
    FeatureComparison fc;
    fc.name = fa[i].name;
    fc.unit = fa[i].unit;
    fc.ks = ks_two_sample(fa[i].values, fb[i].values);
    fc.median_a = median(fa[i].values);
    fc.median_b = median(fb[i].values);
    c.features.push_back(std::move(fc));
  }
  const auto events_a = acq::read_events(required_events_tsv(c.motion_a));
  const auto events_b = acq::read_events(required_events_tsv(c.motion_b));
  if (!same_schedule(events_a, events_b)) {
    c.path_note = "the sessions ran different schedules";
  } else {
    c.path = path_distance(acq::read_motion(c.motion_a), acq::read_motion(c.motion_b));
    if (!c.path) c.path_note = "the paths have no valid samples at common times";
  }
  return c;
}

nlohmann::json comparison_to_json(const SessionComparison& c) {
  nlohmann::json features = nlohmann::json::object();
  for (const auto& f : c.features) {
    features[f.name] = {{"ks", f.ks.statistic}, {"p", f.ks.p_value},      {"n_a", f.ks.n_a},
                        {"n_b", f.ks.n_b},      {"median_a", f.median_a}, {"median_b", f.median_b},
                        {"unit", f.unit}};
  }
  nlohmann::json path = nullptr;
  if (c.path) {
    path = {{"mean_mm", c.path->mean_mm}, {"p95_mm", c.path->p95_mm}, {"samples", c.path->samples}};
  }
  return {{"features", features},
          {"path", path},
          {"path_note", c.path_note},
          {"session_a", c.motion_a.string()},
          {"session_b", c.motion_b.string()}};
}

void print_comparison(const SessionComparison& c, std::ostream& out) {
  out << "A         " << c.motion_a.string() << "\nB         " << c.motion_b.string() << "\n";
  out << "feature          KS       p  n_a  n_b    median A    median B  unit\n";
  for (const auto& f : c.features) {
    char line[160];
    std::snprintf(line, sizeof line, "%-14s %5.3f %7.3g %4d %4d %11.4g %11.4g  %s\n",
                  f.name.c_str(), f.ks.statistic, f.ks.p_value, f.ks.n_a, f.ks.n_b, f.median_a,
                  f.median_b, f.unit.empty() ? "count" : f.unit.c_str());
    out << line;
  }
  if (c.path) {
    char line[128];
    std::snprintf(line, sizeof line,
                  "path      mean %.2f mm, 95th percentile %.2f mm (%d samples)\n", c.path->mean_mm,
                  c.path->p95_mm, c.path->samples);
    out << line;
  } else {
    out << "path      not compared: " << c.path_note << "\n";
  }
}

}  // namespace chaserig::experiments
