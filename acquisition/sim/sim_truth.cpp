// Ground-truth JSON of a simulated session, streamed: items go to parts files as they happen and
// are joined into one JSON text at the end; times on the session's latency base, metres.
#include "acquisition/sim/sim_truth.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "acquisition/dataset/file_io.hpp"

namespace chaserig::acquisition {

namespace fs = std::filesystem;

namespace {

// Appends the items of one parts file, one per line, with the layout of a JSON array written
// one item per line. A last line without its newline was torn by a crash and is left out.
void copy_items(const fs::path& part, AppendFile& out) {
  std::ifstream in(part, std::ios::binary);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (in.eof() || line.empty()) break;
    out.append(first ? "\n    " : ",\n    ");
    out.append(line);
    first = false;
  }
}

std::unique_ptr<AppendFile> open_part(const fs::path& path) {
  fs::remove(path);  // left by a killed run whose session folder was removed since
  return std::make_unique<AppendFile>(path);
}

void append_line(AppendFile& part, const nlohmann::json& item) {
  part.append(item.dump() + "\n");
  part.flush();
}

}  // namespace

SimTruthParts sim_truth_parts(const SessionPaths& paths) {
  const std::string truth = paths.sim_truth_json().string();
  return {truth + ".head.part", truth + ".reaches.part", truth + ".targets.part"};
}

SimTruthWriter::SimTruthWriter(SessionPaths paths, const fitting::ModelParams& params,
                               Vec3 initial_hand, const SimTruthInfo& info)
    : paths_(std::move(paths)) {
  const SimTruthParts parts = sim_truth_parts(paths_);
  fs::create_directories(parts.head.parent_path());
  fs::remove(parts.head);
  const auto root = paths_.dataset / "derivatives" / "chaserig-sim";
  if (!fs::exists(root / "dataset_description.json")) {
    write_json_atomically(root / "dataset_description.json",
                          {{"Name", "ChaseRig simulated-subject ground truth"},
                           {"BIDSVersion", "1.9.0"},
                           {"DatasetType", "derivative"},
                           {"GeneratedBy", {{{"Name", "chaserig-sim"}, {"Version", "0.1.0"}}}}});
  }
  reaches_ = open_part(parts.reaches);
  targets_ = open_part(parts.targets);
  const nlohmann::json head = {{"model", fitting::model_to_json(params)},
                               {"seed", info.seed},
                               {"rate_hz", info.rate_hz},
                               {"noise_mm", info.noise_mm},
                               {"hover_mm", info.hover_mm},
                               {"initial_hand", initial_hand},
                               {"time_base", "latency: seconds since session start"}};
  std::string text;
  for (const auto& [key, value] : head.items())
    text += "  \"" + key + "\": " + value.dump() + ",\n";
  // Written last: its presence tells finish_sim_truth() that the parts are a run's.
  write_file_atomically(parts.head, text);
}

void SimTruthWriter::add_reach(const fitting::PlannedReach& r) {
  append_line(*reaches_, {{"onset", r.onset_s},
                          {"duration", r.duration_s},
                          {"start", r.start},
                          {"displacement", r.displacement},
                          {"amplitude", norm(r.displacement)},
                          {"target", r.target_index},
                          {"corrective", r.corrective}});
}

void SimTruthWriter::add_target(const SimTruthTarget& t) {
  append_line(*targets_, {{"index", t.index}, {"onset", t.onset_s}, {"position", t.position_m}});
}

void SimTruthWriter::finish() {
  reaches_->close();
  targets_->close();
  finish_sim_truth(paths_);
}

bool finish_sim_truth(const SessionPaths& paths) {
  const SimTruthParts parts = sim_truth_parts(paths);
  if (!fs::exists(parts.head)) return false;
  write_stream_atomically(paths.sim_truth_json(), [&](AppendFile& out) {
    out.append("{\n");
    out.append(read_text_file(parts.head));
    out.append("  \"reaches\": [");
    copy_items(parts.reaches, out);
    out.append("\n  ],\n  \"targets\": [");
    copy_items(parts.targets, out);
    out.append("\n  ]\n}\n");
  });
  // The header first: once it is gone, leftover parts are never mistaken for a run's.
  fs::remove(parts.head);
  fs::remove(parts.reaches);
  fs::remove(parts.targets);
  return true;
}

}  // namespace chaserig::acquisition
