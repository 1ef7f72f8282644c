// Writing a session's samples as comma-separated text.
#include "experiments/csv_file.hpp"

#include <cstdio>

namespace chaserig::experiments {

std::string csv_text(const acquisition::MotionRecording& rec) {
  std::string out = "time_s,finger_x_m,finger_y_m,finger_z_m,valid\n";
  char row[128];
  for (std::size_t i = 0; i < rec.latency_s.size(); ++i) {
    const auto& p = rec.finger_m[i];
    if (rec.valid[i]) {
      std::snprintf(row, sizeof row, "%.6f,%.7f,%.7f,%.7f,1\n", rec.latency_s[i], p[0], p[1], p[2]);
    } else {
      std::snprintf(row, sizeof row, "%.6f,,,,0\n", rec.latency_s[i]);
    }
    out += row;
  }
  return out;
}

}  // namespace chaserig::experiments
