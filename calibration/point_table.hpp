// The point-pair table read by `chaserig calibrate points --points FILE` (and written by its live
// capture with --save-points): one pair per line,
// "capture_x,capture_y,capture_z,screen_x,screen_y,screen_z" in metres, separated by commas, tabs
// or spaces; lines starting with '#' and a first line starting with "capture_x" are skipped.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "calibration/point_registration.hpp"

namespace chaserig::calibration {

// Throws InputError "FILE:LINE: ..." for the first malformed line.
std::vector<PointPair> read_point_table(const std::string& path);
std::vector<PointPair> parse_point_table(std::istream& in, const std::string& where);
// Writes pairs in the format read_point_table reads, with a header line; throws on a write error.
void write_point_table(const std::string& path, const std::vector<PointPair>& pairs);

}  // namespace chaserig::calibration
