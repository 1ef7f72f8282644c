// Importing a recording from elsewhere: a delimited text file with a time column and 2 or 3
// position columns, converted to seconds and metres and written as a ChaseRig session.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "acquisition/dataset/position_frame.hpp"
#include "acquisition/dataset/session_writer.hpp"

namespace chaserig::acquisition {

struct CsvImportOptions {
  int time_col = 1;           // columns counted from 1
  double time_scale = 1.0;    // to seconds: 1 for s, 1e-3 for ms
  std::vector<int> pos_cols;  // 2 or 3 columns; a missing z is 0
  double pos_scale = 1.0;     // to metres: 1, 1e-2, 1e-3
  int skip_rows = -1;         // -1: detect header rows (lines whose fields are not numbers)
  PositionFrame position_frame = PositionFrame::Unknown;  // as the operator states it
};

// A rate outside these warns that the time unit is probably wrong.
inline constexpr double kMinPlausibleRate_hz = 20.0;
inline constexpr double kMaxPlausibleRate_hz = 10000.0;

struct CsvImportResult {
  SessionPaths paths;
  std::size_t rows = 0;
  std::size_t invalid = 0;  // rows with a missing or non-finite position
  double duration_s = 0.0;
  double rate_hz = 0.0;               // the mean rate of the regular steps (mean_step_rate_hz)
  std::vector<std::string> warnings;  // implausible units, irregular timing
};

// Throws InputError naming the file and line: a time column going backwards, too few
// columns, a non-numeric time, an empty file. Positions that are NaN or missing become n/a rows.
CsvImportResult import_csv(const std::filesystem::path& csv, const CsvImportOptions& options,
                           const SessionPaths& out);

}  // namespace chaserig::acquisition
