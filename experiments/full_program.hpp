// Where chaserig-full is (beside the running executable in the build tree, or in the installed
// libexec folder) and handing a command line to it in the same process (exec).
#pragma once

#include <filesystem>
#include <optional>

namespace chaserig::experiments {

// chaserig-full beside `exe` (the build tree), else at `exe`'s folder / `from_bin` (installed);
// nothing if neither exists.
std::optional<std::filesystem::path> find_full_program(const std::filesystem::path& exe,
                                                       const std::filesystem::path& from_bin);

// Replaces this process with chaserig-full (found as above from /proc/self/exe) on the same
// arguments (same pid, signals, terminal); returns only if it cannot, after printing why, with the
// internal-error exit code.
int exec_full_program(char** argv, const std::filesystem::path& from_bin);

}  // namespace chaserig::experiments
