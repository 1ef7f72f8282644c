// Stimulus matching (the paper's features 1-4): which target each submovement serves, reaction
// times, primary and corrective reaches, and targets never reached. Rules in match_stimuli below.
#pragma once

#include <optional>
#include <vector>

#include "fitting/stimulus.hpp"
#include "fitting/submovement.hpp"

namespace chaserig::fitting {

// How a stimulus on the screen becomes a 3-D point to compare the hand with.
enum class TargetDepth {
  kHoverPlane,  // x, y of the stimulus at the hand's typical height (MatchOptions::hover_z_m, or
                // the median end height of the submovements): the model's 3-D view, so distances
                // and per-axis errors (x, y, z) are those the generative model draws
  kStimulusZ,   // the stimulus z as given (targets shown in 3-D)
  kScreenXY,    // compare in x, y only: z is ignored and endpoint errors have two axes
};

struct MatchOptions {
  TargetDepth depth = TargetDepth::kHoverPlane;
  std::optional<double> hover_z_m;  // kHoverPlane: fixed height instead of the median estimate
  // No submovement serves a stimulus shown less than this before its onset (people cannot react
  // faster; must sit below the subject's reaction time minus the onset error of the fit).
  double min_reaction_s = 0.08;
  // A submovement starting more than this before the end of the reach it follows (same stimulus)
  // is part of that reach (an extra via point of a curved or split reach), not a correction.
  double overlap_tolerance_s = 0.05;
  double min_amplitude_m = 0.005;  // smaller reaches serve nothing (decomposition noise, drift)
  // A serving reach moves at least this fraction of its distance to the target (drift and
  // spurious steps do not; the model's reaches do unless their jitter is as large as l).
  double min_coverage = 0.25;
  // A part smaller than this fraction of the largest part of its reach (or than min_amplitude_m)
  // does not set the reach's onset and end, so a spurious pulse cannot stretch a reach.
  double timing_min_fraction = 0.2;
};

// One reach toward a stimulus: a serving submovement, with any that overlap it merged in.
struct MatchedReach {
  std::vector<int> parts;  // indices into the submovement list, in onset order
  // Timing of the parts large enough to set it (MatchOptions::timing_min_fraction).
  double onset_s = 0.0;  // earliest onset
  double end_s = 0.0;    // latest end
  Vec3 start_m{};        // first part's start: the previous reach target (z is 0 under kScreenXY)
  Vec3 end_m{};          // last part's end: this reach's target
  double distance_m = 0.0;  // l = |target - start|
  Vec3 error_m{};           // end - target, per axis

  double duration_s() const { return end_s - onset_s; }
  double amplitude_m() const { return norm(end_m - start_m); }
  int n_via_points() const { return static_cast<int>(parts.size()) - 1; }
};

struct StimulusMatch {
  int index = 0;
  double onset_s = 0.0;
  Vec3 target_m{};                      // the point compared with the hand (see TargetDepth)
  std::optional<MatchedReach> primary;  // none: never reached (it moved before the subject reacted)
  std::vector<MatchedReach> corrections;  // later, smaller reaches to the same still-shown target

  bool reached() const { return primary.has_value(); }
  // Onset of the primary reach minus the stimulus onset; none when never reached.
  std::optional<double> reaction_time_s() const {
    if (!primary) return std::nullopt;
    return primary->onset_s - onset_s;
  }
  int n_corrective() const { return static_cast<int>(corrections.size()); }
};

struct StimulusMatching {
  std::vector<StimulusMatch> stimuli;  // one per input stimulus, same order
  double target_z_m = 0.0;             // the height targets were compared at (kHoverPlane, else 0)
  int n_submovements = 0;
  int n_unassigned = 0;  // submovements serving no stimulus
  int error_axes = 3;    // axes of MatchedReach::error_m that carry data: 2 under kScreenXY
};

// Pairs each submovement with the stimulus it serves and sets Submovement::stimulus (to the
// stimulus's `index`, or resets it when it serves none). Both lists must be sorted by onset;
// a list out of order or a non-finite value throws std::runtime_error naming the item.
//
// Rules, designed to survive decomposition errors (onsets and durations off by ~10 ms, a missed
// small submovement, a spurious one):
// 1. Timing: a submovement is a candidate for the latest stimulus shown at least min_reaction_s
//    before its onset. A target served before the next one appeared is its own; a reach cannot
//    serve a target the subject had not yet seen.
// 2. Grouping: a stimulus's candidates are merged into reaches, a candidate joining the previous
//    reach when it starts more than overlap_tolerance_s before that reach ends (feature 4: a
//    curved reach with an extra via point, or one reach split in two by the decomposition).
//    Superposed reaches toward different targets (feature 3) stay apart, as rule 1 splits them.
//    A reach's onset and end come from its parts of at least timing_min_fraction of its largest.
// 3. Serving: a reach serves its stimulus when it moves at least min_amplitude_m and at least
//    min_coverage of its distance, and heads toward the target (its displacement has a positive
//    component toward it). It need not end nearer than it started: a sloppy reach to a near
//    target may overshoot. Candidates in reaches that do not serve serve nothing.
// 4. Primary: the first serving reach is the primary (feature 1, or 2 when it misses); the
//    reaction time is its onset minus the stimulus onset. Later serving reaches are corrective
//    (feature 2). A stimulus without a serving reach was never reached.
// Distances and errors are taken from the submovements' start and end (the chain of reach
// targets), not from the hand position, as the model measures a reach from the previous goal.
StimulusMatching match_stimuli(std::vector<Submovement>& submovements,
                               const std::vector<Stimulus>& stimuli,
                               const MatchOptions& options = {});

}  // namespace chaserig::fitting
