// Finding chaserig-full from /proc/self/exe and exec'ing it, so a command that needs the drivers
// pays for loading them and one that works on files does not.
#include "experiments/full_program.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <system_error>

#include "experiments/exit_codes.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

std::optional<fs::path> find_full_program(const fs::path& exe, const fs::path& from_bin) {
  for (const fs::path& candidate :
       {exe.parent_path() / "chaserig-full", exe.parent_path() / from_bin}) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

int exec_full_program(char** argv, const fs::path& from_bin) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const auto full = ec ? std::nullopt : find_full_program(exe, from_bin);
  if (!full) {
    std::cerr << "chaserig: error: chaserig-full (the commands that drive devices and windows) "
                 "is neither beside "
              << exe.string() << " nor at " << (exe.parent_path() / from_bin).string()
              << ": reinstall ChaseRig\n";
    return kExitInternal;
  }
  ::execv(full->c_str(), argv);
  std::cerr << "chaserig: error: cannot run " << full->string() << ": " << std::strerror(errno)
            << "\n";
  return kExitInternal;
}

}  // namespace chaserig::experiments
