// Synthetic chasing sessions for the fitting tests and benchmarks: the generative model run on a
// random schedule, its reaches as submovements, the hand sampled with tracker noise (for the
// decomposition), and decomposition-like perturbations of the submovements (onset and duration
// errors, missed small submovements, spurious ones, long reaches split in two through a via point).
#pragma once

#include <cstdint>
#include <vector>

#include "fitting/chasing_subject.hpp"
#include "fitting/preprocess.hpp"
#include "fitting/stimulus.hpp"
#include "fitting/submovement.hpp"

namespace chaserig::fitting::synthetic {

struct SessionSpec {
  double duration_s = 600.0;
  double min_interval_s = 0.1;  // the schedule's intervals are uniform in [min, max]
  double max_interval_s = 1.6;
  double screen_width_m = 0.8856;  // positions uniform on the screen minus the margin
  double screen_height_m = 0.4981;
  double margin_m = 0.05;
  double hover_z_m = 0.02;  // the subject chases targets at this height above the screen
};

struct SyntheticSession {
  std::vector<Stimulus> stimuli;          // z = 0: the screen plane, as an events file records them
  std::vector<PlannedReach> reaches;      // ground truth, in onset order
  std::vector<Submovement> submovements;  // the reaches as a perfect decomposition gives them
  Vec3 initial_hand{};                    // the screen centre, at the hover height
};

SyntheticSession simulate_session(const ModelParams& params, std::uint64_t seed,
                                  const SessionSpec& spec = {});
// A reach as the submovement a perfect decomposition gives (SyntheticSession::submovements).
Submovement to_submovement(const PlannedReach& r);

struct Sampling {
  double rate_hz = 240.0;
  double noise_m = 0.5e-3;  // Gaussian, per axis
  std::uint64_t seed = 1;
};

// The session's hand from t = 0 to duration_s, as a tracker samples it.
RawTrajectory sample_trajectory(const SyntheticSession& session, double duration_s,
                                const Sampling& sampling = {});
// The hand at the given (nondecreasing) times, e.g. a tracker's jittered ones; rate_hz unused.
RawTrajectory sample_trajectory_at(const SyntheticSession& session,
                                   const std::vector<double>& times_s,
                                   const Sampling& sampling = {});

struct Perturbation {
  double onset_sd_s = 0.01;
  double duration_sd_s = 0.01;
  double endpoint_sd_m = 0.001;  // per axis, on each reach target
  double drop_below_m = 0.015;   // submovements smaller than this are missed with...
  double drop_probability = 0.3;
  double spurious_per_s = 0.1;  // spurious submovements of 2 mm to 1 cm in random directions
  double split_above_m = 0.1;   // reaches longer than this are split in two with...
  double split_probability = 0.05;
};

struct PerturbedSubmovements {
  std::vector<Submovement> submovements;  // sorted by onset, starts chained from the first
  std::vector<int> source;  // index of the true submovement each came from, -1 for spurious
};

// The chain of reach targets is kept: a missed submovement's displacement goes to the next one,
// a spurious one's is taken back by the next one, as a decomposition fitting positions would do.
PerturbedSubmovements perturb(const std::vector<Submovement>& truth, std::uint64_t seed,
                              const Perturbation& p = {});

}  // namespace chaserig::fitting::synthetic
