// Fuzzes the session sidecars as `chaserig recover` reads them: the input becomes the _events.json
// and the _motion.json of an interrupted session with a valid motion file, which is then closed.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "acquisition/dataset/session_format.hpp"
#include "acquisition/dataset/session_recovery.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Removed when libFuzzer exits (static destructors run on its exit(); a crash leaves it).
  static const chaserig::testing_support::TempDir scratch("fuzz_json");
  static const fs::path session = scratch.path() / "sub-1/ses-1";
  const fs::path motion = session / "motion";
  fs::remove_all(session);
  fs::create_directories(motion);
  const std::string prefix = "sub-1_ses-1_task-chase";
  std::ofstream(motion / (prefix + "_tracksys-x_channels.tsv"))
      << chaserig::acquisition::channels_tsv_text();
  namespace acq = chaserig::acquisition;
  std::ofstream(motion / (prefix + "_tracksys-x_motion.tsv"))
      << acq::motion_row(0.0, {0.1, 0.2, 0.0}, true)
      << acq::motion_row(0.01, {0.1, 0.2, 0.0}, true);
  acq::TargetEvent e;
  e.duration_s = 1.0;
  std::ofstream(motion / (prefix + "_events.tsv")) << acq::events_header() << acq::event_row(e);
  for (const char* sidecar : {"_events.json", "_tracksys-x_motion.json"}) {
    std::ofstream(motion / (prefix + sidecar), std::ios::binary)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    chaserig::acquisition::recover_session(session);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
