// Test helpers for the experiments tests: running a command and capturing its output and exit
// code, and locating the BIDS validator (the temporary folder is tests/temp_dir.hpp).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/temp_dir.hpp"

namespace chaserig::testing_support {

#ifdef CHASERIG_EXE
// The chaserig program under test: each test program that runs it defines CHASERIG_EXE.
inline const std::string kExe = CHASERIG_EXE;
#endif

// "k0", "s1": a label and a number. Appended, not "k" + std::to_string(n): GCC 12 at -O3 raises a
// -Wrestrict false positive on operator+(const char*, std::string&&), which breaks a Release
// build under -Werror.
inline std::string numbered(const char* label, int n) {
  return std::string(label).append(std::to_string(n));
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` through the shell; `merge_stderr` false drops stderr (for parsing stdout).
inline CommandResult run_command(const std::string& command, bool merge_stderr = true) {
  CommandResult r;
  FILE* pipe = ::popen((command + (merge_stderr ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string bids_validator() {
  for (std::string dir : {std::string(CHASERIG_TOOLS), std::string("/opt/chaserig-tools")}) {
    if (dir.empty()) continue;
    const auto exe = std::filesystem::path(dir) / "node_modules" / ".bin" / "bids-validator";
    if (std::filesystem::exists(exe)) return exe.string();
  }
  return {};
}

// The official validator's errors on `dataset` (an empty array when it is valid); the
// validator's absence is itself an error, since scripts/setup installs it.
inline nlohmann::json bids_validator_errors(const std::filesystem::path& dataset) {
  const std::string validator = bids_validator();
  if (validator.empty()) {
    return nlohmann::json::array({"bids-validator not found: run scripts/setup"});
  }
  const auto out = run_command(validator + " --json " + dataset.string(), false);
  const auto begin = out.output.find('{');
  if (begin == std::string::npos) return nlohmann::json::array({"no report: " + out.output});
  return nlohmann::json::parse(out.output.substr(begin))["issues"]["errors"];
}

}  // namespace chaserig::testing_support
