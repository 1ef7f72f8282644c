// Fuzzes CSV import: the input is a recording imported into a fresh session each time.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "acquisition/dataset/csv_import.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path dir =
      fs::temp_directory_path() / ("chaserig_fuzz_csv_" + std::to_string(::getpid()));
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
