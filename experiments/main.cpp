// The chaserig program as a user starts it: the commands on files (file_commands.cpp) run here,
// linked without OpenCV, GLFW or the drivers; every other command runs in chaserig-full.
#include <cstring>

#include "experiments/allocation_policy.hpp"
#include "experiments/full_program.hpp"
#include "experiments/program.hpp"

int main(int argc, char** argv) {
  namespace ex = chaserig::experiments;
  const bool here = argc > 1 && (std::strcmp(argv[1], "--version") == 0 ||
                                 ex::names_command(argv[1], ex::file_commands()));
  if (here) {
    ex::reuse_freed_memory();
    return ex::run_program(argc, argv, ex::file_commands());
  }
  // Where `cmake --install` puts chaserig-full, relative to the installed chaserig.
  return ex::exec_full_program(argv, CHASERIG_FULL_FROM_BIN);
}
