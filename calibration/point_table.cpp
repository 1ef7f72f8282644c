// Parses the point-pair table line by line (through the shared delimited-text reader), and
// writes one.
#include "calibration/point_table.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "fitting/core/delimited_text.hpp"

namespace chaserig::calibration {

std::vector<PointPair> read_point_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  return parse_point_table(in, path);
}

std::vector<PointPair> parse_point_table(std::istream& in, const std::string& path) {
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<PointPair> pairs;
  const auto lines = split_lines(text.str()).lines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.compare(first, 9, "capture_x") == 0) continue;
    // Hand-made tables mix tabs and blanks: a tab separates like any other whitespace here.
    const Delimiter d = detect_delimiter(line);
    const auto fields = split_fields(line, d == Delimiter::kTab ? Delimiter::kWhitespace : d);
    if (fields.size() != 6) {
      throw line_error(path, i + 1, "expected 6 numbers (capture x y z, screen x y z in metres)");
    }
    double v[6];
    for (std::size_t k = 0; k < 6; ++k) {
      if (!parse_finite_double(fields[k], v[k])) {
        throw line_error(path, i + 1, "'" + fields[k] + "' is not a number");
      }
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
