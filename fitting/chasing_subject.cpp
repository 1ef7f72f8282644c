// The causal generative model: targets enter the reach list after the reaction time unless they
// moved first, goals and durations get the model's jitter, reaches superpose, misses are corrected.
#include "fitting/chasing_subject.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace chaserig::fitting {

ChasingSubject::ChasingSubject(const ModelParams& params, std::uint64_t seed, Vec3 initial_hand)
    : params_(params),
      rng_(seed),
      initial_hand_(initial_hand),
      last_goal_(initial_hand),
      settled_(initial_hand) {}

void ChasingSubject::show_target(int index, double onset_s, Vec3 position) {
  if (onset_s < last_onset_s_) {
    throw std::invalid_argument("ChasingSubject: target onsets must not decrease");
  }
  last_onset_s_ = onset_s;
  targets_.push_back({index, onset_s, position});
}

void ChasingSubject::plan_reach(double onset_s, const Target& target, bool corrective) {
  const double distance = norm(target.position - last_goal_);
  const double jitter = params_.eps_target_m(distance);
  Vec3 goal = target.position;
  for (double& g : goal) g += jitter * uniform();
  const double duration = std::max(
      kMinReachDuration_s, params_.reach_duration_s(distance) + params_.eps_reach_s * uniform());
  PlannedReach r;
  r.onset_s = onset_s;
  r.duration_s = duration;
  r.start = last_goal_;
  r.displacement = goal - last_goal_;
  r.target_index = target.index;
  r.corrective = corrective;
  reaches_.push_back(r);
  if (on_reach_planned_) on_reach_planned_(r);
  last_goal_ = goal;
  correction_pending_ = true;
}

void ChasingSubject::advance_to(double t_s) {
  if (t_s < planned_until_s_) {
    throw std::invalid_argument("ChasingSubject: time must not go backwards");
  }
  planned_until_s_ = t_s;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  for (;;) {
    // The two kinds of due event, taken in time order: the next target's activation and the end
    // of the latest reach (where a miss triggers a correction).
    double activation = kNever;
    if (next_activation_ < targets_.size()) {
      activation = targets_[next_activation_].onset_s + params_.t_reaction_s;
    }
    double reach_end = correction_pending_ ? reaches_.back().end_s() : kNever;
    if (std::min(activation, reach_end) > t_s) break;

    if (reach_end <= activation) {
      correction_pending_ = false;
      const PlannedReach& last = reaches_.back();
      // The target this reach served must still be the one shown: none newer by its end.
      const auto served = std::find_if(targets_.begin(), targets_.end(), [&](const Target& g) {
        return g.index == last.target_index;
      });
      const bool still_shown = served != targets_.end() &&
                               (served + 1 == targets_.end() || (served + 1)->onset_s > reach_end);
      if (still_shown && norm(last.end() - served->position) > params_.correction_threshold_m &&
          corrections_for_target_ < kMaxCorrectionsPerTarget) {
        ++corrections_for_target_;
        plan_reach(reach_end, *served, true);
      }
      continue;
    }

    const Target& target = targets_[next_activation_++];
    const bool moved_first =
        next_activation_ < targets_.size() && targets_[next_activation_].onset_s < activation;
    if (moved_first) continue;  // the target moved before the subject reacted: never reached
    corrections_for_target_ = 0;
    plan_reach(activation, target, false);
  }
  forget_unservable_targets();
}

// A new reach serves either a target not yet activated or, as a correction, the target of the
// last reach while its end is still to be checked; no other target can be needed again.
void ChasingSubject::forget_unservable_targets() {
  std::size_t keep_from = next_activation_;
  if (correction_pending_) {
    const int served = reaches_.back().target_index;
    const auto it = std::find_if(targets_.begin(), targets_.end(),
                                 [&](const Target& g) { return g.index == served; });
    keep_from = std::min(keep_from, static_cast<std::size_t>(it - targets_.begin()));
  }
  targets_.erase(targets_.begin(), targets_.begin() + static_cast<std::ptrdiff_t>(keep_from));
  next_activation_ -= keep_from;
}

Vec3 ChasingSubject::position_at(double t_s) {
  advance_to(t_s);
  // A reach whose correction is still pending ends after t (advance_to took every earlier end),
  // so the last reach stays while advance_to may need it.
  while (!reaches_.empty() && reaches_.front().end_s() <= t_s) {
    settled_ = settled_ + reaches_.front().displacement;
    reaches_.pop_front();
  }
  Vec3 p = settled_;
  for (const auto& r : reaches_) p = p + r.offset_at(t_s);
  return p;
}

Vec3 ChasingSubject::velocity_at(double t_s) {
  advance_to(t_s);
  Vec3 v{};
  for (const auto& r : reaches_) v = v + r.velocity_at(t_s);
  return v;
}

Vec3 hand_position(const std::vector<PlannedReach>& reaches, Vec3 initial_hand, double t_s) {
  Vec3 p = initial_hand;
  for (const auto& r : reaches) p = p + r.offset_at(t_s);
  return p;
}

}  // namespace chaserig::fitting
