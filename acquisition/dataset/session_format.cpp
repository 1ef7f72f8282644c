// Printing the session tables; a fixed number of decimals keeps replays byte-identical.
#include "acquisition/dataset/session_format.hpp"

#include <cstdio>
#include <stdexcept>

namespace chaserig::acquisition {

const std::vector<Channel>& session_channels() {
  static const std::vector<Channel> channels = {
      {"latency", "n/a", "LATENCY", "n/a", "s"},
      {"finger_x", "x", "POS", "finger", "m"},
      {"finger_y", "y", "POS", "finger", "m"},
      {"finger_z", "z", "POS", "finger", "m"},
  };
  return channels;
}

std::string channels_tsv_text() {
  std::string out = "name\tcomponent\ttype\ttracked_point\tunits\n";
  for (const auto& c : session_channels()) {
    out += c.name + "\t" + c.component + "\t" + c.type + "\t" + c.tracked_point + "\t" + c.units +
           "\n";
  }
  return out;
}

std::string events_header() {
  return "onset\tduration\ttrial_type\ttarget_x\ttarget_y\ttarget_px_x\ttarget_px_y\tframe\n";
}

nlohmann::json events_sidecar() {
  return {
      {"onset",
       {{"Description",
         "Time the target appeared, seconds since session start "
         "(the latency channel's time base)"},
        {"Units", "s"}}},
      {"duration", {{"Description", "How long the target stayed at this place"}, {"Units", "s"}}},
      {"trial_type",
       {{"Description", "Kind of event"},
        {"Levels", {{"target", "The chasing target appeared at a new place"}}}}},
      {"target_x", {{"Description", "Target centre, screen frame x (right)"}, {"Units", "m"}}},
      {"target_y", {{"Description", "Target centre, screen frame y (up)"}, {"Units", "m"}}},
      {"target_px_x",
       {{"Description", "Target centre in display pixels, origin top-left, u right"},
        {"Units", "pixel"}}},
      {"target_px_y",
       {{"Description", "Target centre in display pixels, origin top-left, v down"},
        {"Units", "pixel"}}},
      {"frame",
       {{"Description",
         "Presenter frame counter of the flip that showed the target; n/a for "
         "the headless presenter"}}},
  };
}

namespace {

// printf into a string: a stack buffer for the usual row, the exact size when a value is huge
// (an imported file may hold anything finite).
template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[128];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n < 0) throw std::runtime_error("cannot format a session row");
  if (static_cast<std::size_t>(n) < sizeof buf)
    return std::string(buf, static_cast<std::size_t>(n));
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt, args...);
  out.resize(static_cast<std::size_t>(n));
  return out;
}

}  // namespace

std::string motion_row(double latency_s, const std::array<double, 3>& p, bool valid) {
  return valid ? format("%.6f\t%.7f\t%.7f\t%.7f\n", latency_s, p[0], p[1], p[2])
               : format("%.6f\tn/a\tn/a\tn/a\n", latency_s);
}

std::string event_row(const TargetEvent& e) {
  std::string row = format("%.6f\t%.6f\ttarget\t%.6f\t%.6f\t%.2f\t%.2f\t", e.onset_s, e.duration_s,
                           e.x_m, e.y_m, e.px_x, e.px_y);
  row += e.frame ? std::to_string(*e.frame) : "n/a";
  return row + "\n";
}

std::string with_event_duration(std::string_view row, double duration_s) {
  const auto onset_end = row.find('\t');
  const auto duration_end = row.find('\t', onset_end == std::string_view::npos ? 0 : onset_end + 1);
  if (duration_end == std::string_view::npos) return std::string(row);
  std::string out(row.substr(0, onset_end + 1));
  out += format("%.6f", duration_s);  // as event_row prints it
  out.append(row.substr(duration_end));
  return out;
}

}  // namespace chaserig::acquisition
