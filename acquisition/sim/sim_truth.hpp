// The simulated subject's ground truth: every planned reach (onset, duration, start,
// displacement, target served) and every target it saw, as a derivative of the session.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "acquisition/dataset/append_file.hpp"
#include "acquisition/dataset/bids_paths.hpp"
#include "fitting/chasing_subject.hpp"

namespace chaserig::acquisition {

struct SimTruthTarget {
  int index;
  double onset_s;
  Vec3 position_m;
};

struct SimTruthInfo {
  std::uint64_t seed;
  double rate_hz, noise_mm, hover_mm;
};

// Files beside the truth while a run goes on: the header, and one JSON item per line for each
// reach and each target. A killed run leaves them; finish_sim_truth() assembles them.
struct SimTruthParts {
  std::filesystem::path head, reaches, targets;
};
SimTruthParts sim_truth_parts(const SessionPaths& paths);

// Streams the truth to disk as the run goes, so memory does not grow with the session: each
// item is handed to the kernel when it is added (a killed process keeps it), and finish() writes
// DATASET/derivatives/chaserig-sim/sub-ID/ses-ID/sub-ID_ses-ID_task-chase_truth.json from the
// parts by streaming copy, then removes them. Also writes the derivative dataset's
// dataset_description.json. Errors (a full disk) throw std::runtime_error naming the file.
class SimTruthWriter {
 public:
  SimTruthWriter(SessionPaths paths, const fitting::ModelParams& params, Vec3 initial_hand,
                 const SimTruthInfo& info);
  void add_reach(const fitting::PlannedReach& r);
  void add_target(const SimTruthTarget& t);
  void finish();

 private:
  SessionPaths paths_;
  std::unique_ptr<AppendFile> reaches_, targets_;
};

// The truth file of an interrupted run from the parts that reached the disk (a torn last line
// is left out); false when there are no parts (the run finished, or was not simulated).
bool finish_sim_truth(const SessionPaths& paths);

}  // namespace chaserig::acquisition
