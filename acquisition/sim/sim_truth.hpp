// The simulated subject's ground truth: every planned reach (onset, duration, start,
// displacement, target served) and every target it saw, as a derivative of the session.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"
#include "fitting/chasing_subject.hpp"

namespace chaserig::acquisition {

struct SimTruthTarget {
  int index;
  double onset_s;
  fitting::Vec3 position_m;
};

struct SimTruthInfo {
  std::uint64_t seed;
  double rate_hz, noise_mm, hover_mm;
};

// The truth file's JSON text, one reach or target per line; built line by line rather than as
// one JSON tree, so an hour-long session needs about 150 bytes per reach, not kilobytes.
std::string sim_truth_text(const fitting::ChasingSubject& subject,
                           const std::vector<SimTruthTarget>& targets, const SimTruthInfo& info);
// Writes DATASET/derivatives/chaserig-sim/sub-ID/ses-ID/sub-ID_ses-ID_task-chase_truth.json and
// the derivative dataset's own dataset_description.json.
void write_sim_truth(const SessionPaths& paths, const fitting::ChasingSubject& subject,
                     const std::vector<SimTruthTarget>& targets, const SimTruthInfo& info);

}  // namespace chaserig::acquisition
