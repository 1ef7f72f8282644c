// Parses the point-pair table line by line, and writes one.
#include "calibration/point_table.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace chaserig::calibration {

std::vector<PointPair> read_point_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  return parse_point_table(in, path);
}

std::vector<PointPair> parse_point_table(std::istream& in, const std::string& path) {
  std::vector<PointPair> pairs;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.compare(first, 9, "capture_x") == 0) continue;
    for (char& c : line) {
      if (c == ',' || c == '\t' || c == ';' || c == '\r') c = ' ';
    }
    std::istringstream fields(line);
    double v[6];
    int count = 0;
    std::string token;
    while (fields >> token) {
      if (count == 6) {
        count = 7;
        break;
      }
      size_t used = 0;
      try {
        v[count] = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size() || !std::isfinite(v[count])) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + token +
                                 "' is not a number");
      }
      ++count;
    }
    if (count != 6) {
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected 6 numbers (capture x y z, screen x y z in metres)");
    }
    pairs.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  return pairs;
}

void write_point_table(const std::string& path, const std::vector<PointPair>& pairs) {
  std::ofstream out(path);
  out << "capture_x,capture_y,capture_z,screen_x,screen_y,screen_z\n" << std::setprecision(9);
  for (const auto& p : pairs) {
    out << p.capture_m[0] << "," << p.capture_m[1] << "," << p.capture_m[2] << "," << p.screen_m[0]
        << "," << p.screen_m[1] << "," << p.screen_m[2] << "\n";
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write point table");
}

}  // namespace chaserig::calibration
