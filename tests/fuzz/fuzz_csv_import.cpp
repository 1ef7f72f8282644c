// Fuzzes CSV import: the input is a recording imported into a fresh session each time.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "acquisition/dataset/csv_import.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Removed when libFuzzer exits (static destructors run on its exit(); a crash leaves it).
  static const chaserig::testing_support::TempDir scratch("fuzz_csv");
  const fs::path& dir = scratch.path();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path csv = dir / "in.csv";
  std::ofstream(csv, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  chaserig::acquisition::CsvImportOptions o;
  o.time_col = 1;
  o.pos_cols = {2, 3, 4};
  try {
    chaserig::acquisition::import_csv(csv, o, {dir / "ds", "1", "1", "imported", std::nullopt});
  } catch (const std::exception&) {
  }
  return 0;
}
