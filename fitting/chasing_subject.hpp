// The paper's generative chasing model (section 4.1) run causally: it is told each target when it
// appears and plans reaches as a person would, so the `sim:` device and the character share it.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "fitting/core/random.hpp"
#include "fitting/min_jerk.hpp"
#include "fitting/model_params.hpp"

namespace chaserig::fitting {

struct PlannedReach : MinJerkReach {
  int target_index = -1;  // the target this reach serves
  bool corrective = false;
};

class ChasingSubject {
 public:
  ChasingSubject(const ModelParams& params, std::uint64_t seed, Vec3 initial_hand);

  // A target appears at `onset_s` (nondecreasing across calls). Every target whose onset is at or
  // before t must be shown before position_at(t) or advance_to(t) is asked for t.
  void show_target(int index, double onset_s, Vec3 position);
  // Plans every reach due at or before t. t must not decrease between calls.
  void advance_to(double t_s);
  Vec3 position_at(double t_s);  // advance_to(t), then the superposition of eq. 17
  Vec3 velocity_at(double t_s);

  // Called with each reach as it is planned (a planned reach never changes), so a caller can
  // keep or stream the whole history: the subject itself forgets reaches once they have ended
  // and targets once no reach can serve them, so its memory does not grow with the session.
  void on_reach_planned(std::function<void(const PlannedReach&)> listener) {
    on_reach_planned_ = std::move(listener);
  }
  // The reaches that may still move the hand: planned, not yet folded into the settled offset.
  const std::deque<PlannedReach>& running_reaches() const { return reaches_; }
  const ModelParams& params() const { return params_; }
  Vec3 initial_hand() const { return initial_hand_; }

  // A correction is tried at most this many times per target, so a subject whose goal jitter
  // exceeds the threshold at every distance cannot loop forever.
  static constexpr int kMaxCorrectionsPerTarget = 8;
  static constexpr double kMinReachDuration_s = 0.05;

 private:
  struct Target {
    int index;
    double onset_s;
    Vec3 position;
  };
  void plan_reach(double onset_s, const Target& target, bool corrective);
  void forget_unservable_targets();
  double uniform() { return rng_.uniform(-1.0, 1.0); }

  ModelParams params_;
  Rng rng_;
  Vec3 initial_hand_;
  Vec3 last_goal_;
  // Targets from the last reach's (while its correction is pending) or the next to activate on.
  std::deque<Target> targets_;
  double last_onset_s_ = -1e300;
  std::size_t next_activation_ = 0;  // first target not yet entered into the reach list
  bool correction_pending_ = false;  // the last reach has not yet been checked at its end
  int corrections_for_target_ = 0;
  double planned_until_s_ = -1e300;
  // Reaches that ended, in planning order up to the first still running, are dropped from the
  // front with their displacements folded into settled_.
  std::deque<PlannedReach> reaches_;
  Vec3 settled_;
  std::function<void(const PlannedReach&)> on_reach_planned_;
};

// Hand position of the superposed reaches at any time, for analysis and tests.
Vec3 hand_position(const std::vector<PlannedReach>& reaches, Vec3 initial_hand, double t_s);

}  // namespace chaserig::fitting
