// A study protocol: the TOML file `chaserig run --protocol` reads (device, calibration, display
// and the blocks in order), checked whole before anything is recorded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace chaserig::experiments {

enum class BlockKind { Task, Break };

struct ProtocolBlock {
  std::string name;
  BlockKind kind = BlockKind::Task;
  int line = 0;  // where the block's table starts in the protocol file
  // A task: what the subject reads before it (the presenter's instruction screen).
  std::string instructions;
  // A break: the message shown, and how long before Space or Enter (or nothing) ends it.
  std::string message;
  double min_s = 0.0;
  std::optional<double> duration_s;  // a task: one of these; neither: 60 s
  std::optional<int> jumps;
  bool practice = false;  // recorded, marked not for analysis
  std::optional<double> min_interval_s, max_interval_s, margin_mm, target_mm;
  bool manual = false;                // schedule = "manual"
  std::optional<std::uint64_t> seed;  // absent: a fresh one, drawn and recorded per session
};

struct Protocol {
  std::filesystem::path file;
  std::string device;
  std::optional<std::filesystem::path> calibration;  // resolved against the file's folder
  std::optional<std::filesystem::path> display;
  std::string end_message;  // shown when the study ends
  std::vector<ProtocolBlock> blocks;
};

// Reads and checks the whole file: TOML syntax, every key known, every value in range, the
// device URI resolvable and the calibration and display files readable. Throws InputError
// "FILE:LINE: key 'KEY': what is wrong" for the first problem.
Protocol load_protocol(const std::filesystem::path& file);

// The protocol as TOML with its paths absolute and every block's seed as it stands (the runner
// sets the fresh ones first), so running the file again repeats the study exactly.
std::string resolved_protocol_toml(const Protocol& protocol);

}  // namespace chaserig::experiments
