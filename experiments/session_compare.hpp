// Comparing two sessions (`chaserig compare`, and the report's recorded-against-reproduced
// table): per feature the two-sample KS test, and the distance between the paths when both ran
// the same schedule.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fitting/core/ks_test.hpp"

namespace chaserig::experiments {

struct FeatureComparison {
  std::string name;  // duration, peak_speed, amplitude, reaction_time, endpoint_error, corrections
  std::string unit;  // of the samples: "s", "m/s", "m", "" (a count)
  KsResult ks;
  double median_a = 0.0, median_b = 0.0;
};

struct PathDistance {
  double mean_mm = 0.0;
  double p95_mm = 0.0;
  int samples = 0;  // sample times of A at which both paths were valid
};

struct SessionComparison {
  std::filesystem::path motion_a, motion_b;
  std::vector<FeatureComparison> features;  // in chasing_features' order
  std::optional<PathDistance> path;         // only when both ran the same schedule
  std::string path_note;                    // why there is no path distance
};

// Schedules are the same when they show the same number of targets, each within this of the
// other's onset and position.
inline constexpr double kSameOnset_s = 1e-3;
inline constexpr double kSamePosition_m = 1e-4;

// SESSION_A, SESSION_B: a _motion.tsv or a folder holding one. Each is fitted if it has no
// up-to-date FIT_JSON (fit_of_session). The path distance: at each of A's valid samples within
// B's time span, |A - B| with B linearly interpolated between two valid samples. Throws
// InputError naming the file for a session without events or too short to fit, or a feature
// with no samples in one session.
SessionComparison compare_sessions(const std::filesystem::path& session_a,
                                   const std::filesystem::path& session_b);

// {"features": {NAME: {"ks", "p", "n_a", "n_b", "median_a", "median_b", "unit"}},
//  "path": {"mean_mm", "p95_mm", "samples"} or null, "path_note", "session_a", "session_b"}
nlohmann::json comparison_to_json(const SessionComparison& c);
// A table: feature, KS, p, n_a, n_b, medians; then the path line.
void print_comparison(const SessionComparison& c, std::ostream& out);

}  // namespace chaserig::experiments
