// Ground-truth JSON of a simulated session; times on the session's latency base, metres.
#include "acquisition/sim/sim_truth.hpp"

#include <filesystem>

#include "acquisition/dataset/file_io.hpp"

namespace chaserig::acquisition {

nlohmann::json sim_truth_json(const fitting::ChasingSubject& subject,
                              const std::vector<SimTruthTarget>& targets,
                              const SimTruthInfo& info) {
  nlohmann::json reaches = nlohmann::json::array();
  for (const auto& r : subject.reaches()) {
    reaches.push_back({{"onset", r.onset_s},
                       {"duration", r.duration_s},
                       {"start", r.start},
                       {"displacement", r.displacement},
                       {"amplitude", fitting::norm(r.displacement)},
                       {"target", r.target_index},
                       {"corrective", r.corrective}});
  }
  nlohmann::json shown = nlohmann::json::array();
  for (const auto& t : targets) {
    shown.push_back({{"index", t.index}, {"onset", t.onset_s}, {"position", t.position_m}});
  }
  return {{"model", fitting::model_to_json(subject.params())},
          {"seed", info.seed},
          {"rate_hz", info.rate_hz},
          {"noise_mm", info.noise_mm},
          {"hover_mm", info.hover_mm},
          {"initial_hand", subject.initial_hand()},
          {"time_base", "latency: seconds since session start"},
          {"reaches", reaches},
          {"targets", shown}};
}

void write_sim_truth(const SessionPaths& paths, const fitting::ChasingSubject& subject,
                     const std::vector<SimTruthTarget>& targets, const SimTruthInfo& info) {
  const auto file = paths.sim_truth_json();
  std::filesystem::create_directories(file.parent_path());
  const auto root = paths.dataset / "derivatives" / "chaserig-sim";
  if (!std::filesystem::exists(root / "dataset_description.json")) {
    write_json_atomically(root / "dataset_description.json",
                          {{"Name", "ChaseRig simulated-subject ground truth"},
                           {"BIDSVersion", "1.9.0"},
                           {"DatasetType", "derivative"},
                           {"GeneratedBy", {{{"Name", "chaserig-sim"}, {"Version", "0.1.0"}}}}});
  }
  write_json_atomically(file, sim_truth_json(subject, targets, info));
}

}  // namespace chaserig::acquisition
