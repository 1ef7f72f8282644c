// Stimulus matching: timing assigns candidates, overlap merges them into reaches, direction and
// size decide which reaches serve, and the first large one is the primary (rules in the header).
#include "fitting/stimulus_matching.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "fitting/core/statistics.hpp"

namespace chaserig::fitting {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void validate(const std::vector<Submovement>& subs, const std::vector<Stimulus>& stimuli,
              const MatchOptions& o) {
  for (std::size_t i = 0; i < subs.size(); ++i) {
    const Submovement& s = subs[i];
    const std::string where = "stimulus matching: submovement " + std::to_string(i);
    if (!std::isfinite(s.onset_s) || !std::isfinite(s.duration_s) ||
        !std::isfinite(s.amplitude_m) || !finite(s.start_m) || !finite(s.displacement_m)) {
      throw std::runtime_error(where + " has a non-finite onset, duration, start or displacement");
    }
    if (s.duration_s <= 0.0) throw std::runtime_error(where + " has a duration <= 0");
    if (i > 0 && s.onset_s < subs[i - 1].onset_s) {
      throw std::runtime_error(where + " starts before the one preceding it (sort by onset)");
    }
  }
  for (std::size_t i = 0; i < stimuli.size(); ++i) {
    const Stimulus& s = stimuli[i];
    const std::string where = "stimulus matching: stimulus " + std::to_string(s.index);
    if (!std::isfinite(s.onset_s) || !std::isfinite(s.position_m[0]) ||
        !std::isfinite(s.position_m[1]) ||
        (o.depth == TargetDepth::kStimulusZ && !std::isfinite(s.position_m[2]))) {
      throw std::runtime_error(where + " has a non-finite onset or position");
    }
    if (i > 0 && s.onset_s < stimuli[i - 1].onset_s) {
      throw std::runtime_error(where + " is shown before the one preceding it (sort by onset)");
    }
  }
  const bool hover_ok = !o.hover_z_m || std::isfinite(*o.hover_z_m);
  if (!(o.min_reaction_s >= 0.0) || !(o.overlap_tolerance_s >= 0.0) ||
      !(o.min_amplitude_m >= 0.0) || !(o.min_coverage >= 0.0) || !(o.timing_min_fraction >= 0.0) ||
      !hover_ok) {
    throw std::runtime_error("stimulus matching: options must be finite and >= 0");
  }
}

// The hand's typical height: the median end height of the submovements that really move.
double estimate_hover_z(const std::vector<Submovement>& subs, double min_amplitude_m) {
  std::vector<double> z;
  for (const auto& s : subs) {
    if (s.amplitude_m >= min_amplitude_m) z.push_back(s.end_m()[2]);
  }
  if (z.empty()) {
    for (const auto& s : subs) z.push_back(s.end_m()[2]);
  }
  return z.empty() ? 0.0 : median(std::move(z));
}

class Matcher {
 public:
  Matcher(const std::vector<Submovement>& subs, const MatchOptions& o, double target_z)
      : subs_(subs), o_(o), target_z_(target_z) {}

  Vec3 target_of(const Stimulus& s) const {
    Vec3 t = s.position_m;
    if (o_.depth == TargetDepth::kHoverPlane) t[2] = target_z_;
    return project(t);
  }

  // Rule 2: a stimulus's candidates (in onset order) merged into reaches by overlap.
  std::vector<std::vector<int>> group(const std::vector<int>& candidates) const {
    std::vector<std::vector<int>> groups;
    for (int j : candidates) {
      if (groups.empty() ||
          subs_[j].onset_s >= timing(groups.back()).second - o_.overlap_tolerance_s) {
        groups.push_back({j});
      } else {
        groups.back().push_back(j);
      }
    }
    return groups;
  }

  MatchedReach make_reach(const std::vector<int>& parts, const Vec3& target) const {
    MatchedReach r;
    r.parts = parts;
    std::tie(r.onset_s, r.end_s) = timing(parts);
    // Parts are in onset order and each starts where the one before it in the chain ended, so the
    // last part's end includes every displacement in between.
    r.start_m = project(subs_[parts.front()].start_m);
    r.end_m = project(subs_[parts.back()].end_m());
    r.distance_m = norm(target - r.start_m);
    r.error_m = r.end_m - target;
    return r;
  }

  // Rule 3: the reach moves enough, covers enough of its distance, and heads toward the target.
  bool serves(const MatchedReach& r, const Vec3& target) const {
    const double amplitude = r.amplitude_m();
    return amplitude >= o_.min_amplitude_m && amplitude >= o_.min_coverage * r.distance_m &&
           dot(r.end_m - r.start_m, target - r.start_m) > 0.0;
  }

 private:
  Vec3 project(Vec3 p) const {
    if (o_.depth == TargetDepth::kScreenXY) p[2] = 0.0;
    return p;
  }
  // Onset and end of a reach from the parts that set its timing (rule 2's exception for small
  // parts): those of at least min_amplitude_m and timing_min_fraction of the largest part.
  std::pair<double, double> timing(const std::vector<int>& parts) const {
    double largest = 0.0;
    for (int j : parts) largest = std::max(largest, subs_[j].amplitude_m);
    const double floor = std::max(o_.min_amplitude_m, o_.timing_min_fraction * largest);
    double onset = INFINITY, end = -INFINITY;
    for (int j : parts) {
      if (subs_[j].amplitude_m < floor && largest >= o_.min_amplitude_m) continue;
      onset = std::min(onset, subs_[j].onset_s);
      end = std::max(end, subs_[j].end_s());
    }
    return {onset, end};
  }

  const std::vector<Submovement>& subs_;
  const MatchOptions& o_;
  double target_z_;
};

}  // namespace

StimulusMatching match_stimuli(std::vector<Submovement>& submovements,
                               const std::vector<Stimulus>& stimuli, const MatchOptions& options) {
  validate(submovements, stimuli, options);
  StimulusMatching out;
  out.n_submovements = static_cast<int>(submovements.size());
  out.error_axes = options.depth == TargetDepth::kScreenXY ? 2 : 3;
  if (options.depth == TargetDepth::kHoverPlane) {
    out.target_z_m = options.hover_z_m ? *options.hover_z_m
                                       : estimate_hover_z(submovements, options.min_amplitude_m);
  }
  const Matcher m(submovements, options, out.target_z_m);

  // Rule 1: each submovement's candidate is the latest stimulus shown min_reaction_s before it.
  std::vector<std::vector<int>> candidates(stimuli.size());
  std::size_t shown = 0;  // stimuli shown at least min_reaction_s before the current onset
  for (std::size_t j = 0; j < submovements.size(); ++j) {
    Submovement& s = submovements[j];
    s.stimulus.reset();
    while (shown < stimuli.size() && stimuli[shown].onset_s <= s.onset_s - options.min_reaction_s) {
      ++shown;
    }
    if (shown > 0) candidates[shown - 1].push_back(static_cast<int>(j));
  }

  int assigned = 0;
  for (std::size_t k = 0; k < stimuli.size(); ++k) {
    StimulusMatch sm;
    sm.index = stimuli[k].index;
    sm.onset_s = stimuli[k].onset_s;
    sm.target_m = m.target_of(stimuli[k]);
    std::vector<MatchedReach> serving;
    for (const auto& parts : m.group(candidates[k])) {
      MatchedReach r = m.make_reach(parts, sm.target_m);
      if (m.serves(r, sm.target_m)) serving.push_back(std::move(r));
    }
    // Rule 4: the first serving reach is the primary, the later ones are corrective.
    for (std::size_t r = 0; r < serving.size(); ++r) {
      for (int j : serving[r].parts) {
        submovements[j].stimulus = sm.index;
        ++assigned;
      }
      if (r == 0) {
        sm.primary = std::move(serving[r]);
      } else {
        sm.corrections.push_back(std::move(serving[r]));
      }
    }
    out.stimuli.push_back(std::move(sm));
  }
  out.n_unassigned = out.n_submovements - assigned;
  return out;
}

}  // namespace chaserig::fitting
