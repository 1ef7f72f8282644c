// Fuzzes the session readers: the input becomes a motion.tsv, then an events.tsv, of a session
// whose channels.tsv is the real one; both are read or refused with one std::runtime_error.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "acquisition/dataset/session_format.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Removed when libFuzzer exits (static destructors run on its exit(); a crash leaves it).
  static const chaserig::testing_support::TempDir scratch("fuzz_tsv");
  static const fs::path dir = [] {
    const fs::path d = scratch.path() / "sub-1/ses-1/motion";
    fs::create_directories(d);
    std::ofstream(d / "sub-1_ses-1_task-chase_tracksys-x_channels.tsv")
        << chaserig::acquisition::channels_tsv_text();
    return d;
  }();
  const fs::path motion = dir / "sub-1_ses-1_task-chase_tracksys-x_motion.tsv";
  const fs::path events = dir / "sub-1_ses-1_task-chase_events.tsv";
  std::ofstream(motion, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  std::ofstream(events, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    chaserig::acquisition::read_motion(motion);
  } catch (const std::runtime_error&) {
  }
  try {
    chaserig::acquisition::read_events(events);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
