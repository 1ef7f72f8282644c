// Ground-truth JSON of a simulated session; times on the session's latency base, metres.
#include "acquisition/sim/sim_truth.hpp"

#include <filesystem>

#include "acquisition/dataset/file_io.hpp"

namespace chaserig::acquisition {

std::string sim_truth_text(const fitting::ChasingSubject& subject,
                           const std::vector<SimTruthTarget>& targets, const SimTruthInfo& info) {
  const nlohmann::json head = {{"model", fitting::model_to_json(subject.params())},
                               {"seed", info.seed},
                               {"rate_hz", info.rate_hz},
                               {"noise_mm", info.noise_mm},
                               {"hover_mm", info.hover_mm},
                               {"initial_hand", subject.initial_hand()},
                               {"time_base", "latency: seconds since session start"}};
  std::string text = "{\n";
  for (const auto& [key, value] : head.items())
    text += "  \"" + key + "\": " + value.dump() + ",\n";
  text += "  \"reaches\": [";
  const auto& reaches = subject.reaches();
  for (std::size_t i = 0; i < reaches.size(); ++i) {
    const auto& r = reaches[i];
    const nlohmann::json item = {{"onset", r.onset_s},
                                 {"duration", r.duration_s},
                                 {"start", r.start},
                                 {"displacement", r.displacement},
                                 {"amplitude", fitting::norm(r.displacement)},
                                 {"target", r.target_index},
                                 {"corrective", r.corrective}};
    text += (i ? ",\n    " : "\n    ") + item.dump();
  }
  text += "\n  ],\n  \"targets\": [";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto& t = targets[i];
    const nlohmann::json item = {
        {"index", t.index}, {"onset", t.onset_s}, {"position", t.position_m}};
    text += (i ? ",\n    " : "\n    ") + item.dump();
  }
  return text + "\n  ]\n}\n";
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
  write_file_atomically(file, sim_truth_text(subject, targets, info));
}

}  // namespace chaserig::acquisition
