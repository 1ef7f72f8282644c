// chaserig-full: every chaserig command, linked with the drivers, OpenCV and GLFW. The chaserig
// executable hands it the commands that need a device, camera or window (and help, and errors).
#include "experiments/program.hpp"

int main(int argc, char** argv) {
  return chaserig::experiments::run_program(argc, argv, chaserig::experiments::all_commands());
}
