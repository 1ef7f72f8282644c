// Printing the session tables; a fixed number of decimals keeps replays byte-identical.
#include "acquisition/dataset/session_format.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace chaserig::acquisition {

std::vector<Channel> session_channels(const SampleChannels& x, PositionFrame frame) {
  const std::string f = to_string(frame);
  std::vector<Channel> c = {
      {"latency", "n/a", "LATENCY", "n/a", "s"},
      {"finger_x", "x", "POS", "finger", "m", f},
      {"finger_y", "y", "POS", "finger", "m", f},
      {"finger_z", "z", "POS", "finger", "m", f},
  };
  if (x.device_time) c.push_back({"device_time", "n/a", "MISC", "n/a", "s"});
  if (x.arrival_time) c.push_back({"arrival_time", "n/a", "MISC", "n/a", "s"});
  if (x.orientation) {
    for (const char* q : {"w", "x", "y", "z"}) {
      c.push_back(
          {std::string("finger_quat_") + q, std::string("quat_") + q, "ORNT", "finger", "n/a", f});
    }
  }
  if (x.pressure) c.push_back({"finger_pressure", "n/a", "MISC", "finger", "n/a"});
  if (x.tilt) {
    c.push_back({"finger_tilt_x", "n/a", "MISC", "finger", x.tilt_units});
    c.push_back({"finger_tilt_y", "n/a", "MISC", "finger", x.tilt_units});
  }
  if (x.tip) c.push_back({"finger_tip", "n/a", "MISC", "finger", "n/a"});
  if (x.in_range) c.push_back({"finger_in_range", "n/a", "MISC", "finger", "n/a"});
  if (x.touch) c.push_back({"finger_touch", "n/a", "MISC", "finger", "n/a"});
  if (x.quality) c.push_back({"finger_quality", "n/a", "MISC", "finger", x.quality_units});
  if (x.capture_position) {
    for (const char* a : {"x", "y", "z"}) {
      c.push_back({std::string("capture_") + a, a, "POS", "finger", "m", "capture"});
    }
  }
  return c;
}

std::string channels_tsv_text(const std::vector<Channel>& channels) {
  std::string out = "name\tcomponent\ttype\ttracked_point\tunits\treference_frame\n";
  for (const auto& c : channels) {
    out += c.name + "\t" + c.component + "\t" + c.type + "\t" + c.tracked_point + "\t" + c.units +
           "\t" + c.reference_frame + "\n";
  }
  return out;
}

nlohmann::json channels_sidecar(const SampleChannels& x) {
  nlohmann::json j = {
      {"reference_frame",
       {{"Description", "The frame a position or orientation channel is expressed in"},
        {"Levels",
         {{"screen",
           {{"Description",
             "The screen frame: metres from the bottom-left corner of the display's active "
             "area, x right, y up, z out of the screen toward the subject"}}},
          {"capture",
           {{"Description",
             "The tracking device's own frame, not mapped to the "
             "screen"}}},
          {"unknown", {{"Description", "Not stated by the data's source (an imported file)"}}}}}}}};
  // The extra channels this session has, and only those.
  auto describe = [&](bool declared, const char* name, const std::string& what) {
    if (declared) j[name] = {{"Description", what}};
  };
  describe(x.device_time, "device_time", "The device's own timestamp of the sample");
  describe(x.arrival_time, "arrival_time",
           "When the sample's data reached the host, rig clock, seconds since session start");
  describe(x.pressure, "finger_pressure", "Pen or touch pressure, 0-1 of the device range");
  const std::string tilt_unit = x.tilt_units == "deg" ? "degrees" : "the device's logical units";
  describe(x.tilt, "finger_tilt_x",
           "Pen tilt along the surface's x (HID X Tilt, positive toward +x), in " + tilt_unit);
  describe(
      x.tilt, "finger_tilt_y",
      "Pen tilt along the surface's y (HID Y Tilt, positive toward the user, -y), in " + tilt_unit);
  describe(x.tip, "finger_tip", "1 while the pen tip touches the surface");
  describe(x.in_range, "finger_in_range", "1 while the pen is within the device's range");
  describe(x.touch, "finger_touch", "1 while the tracked contact touches");
  describe(x.quality, "finger_quality", x.quality_description);
  return j;
}

std::string events_header(bool with_block) {
  return with_block
             ? "onset\tduration\ttrial_type\ttarget_x\ttarget_y\ttarget_px_x\ttarget_px_y\tframe"
               "\tblock\ttrial\tpractice\n"
             : "onset\tduration\ttrial_type\ttarget_x\ttarget_y\ttarget_px_x\ttarget_px_y\tframe\n";
}

nlohmann::json events_sidecar(bool with_block) {
  nlohmann::json j = {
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
  if (with_block) {
    j["block"] = {{"Description", "Name of the protocol block the target was shown in"}};
    j["trial"] = {{"Description", "Number of the target within its block, from 1"}};
    j["practice"] = {{"Description", "Whether the block was practice: recorded, not for analysis"},
                     {"Levels",
                      {{"0", "A task block, for analysis"},
                       {"1", "A practice block: leave it out of analysis"}}}};
  }
  return j;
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

std::string motion_row(double latency_s, const Sample& s, const SampleChannels& x, TimeNs t0) {
  std::string row = motion_row(latency_s, s.position_m, s.valid);
  if (!x.any()) return row;
  row.pop_back();  // the newline, printed after the extra columns
  auto number = [&](const std::optional<double>& v, const char* fmt) {
    row += v && std::isfinite(*v) ? format(fmt, *v) : std::string("\tn/a");
  };
  auto flag = [&](const std::optional<bool>& v) { row += v ? (*v ? "\t1" : "\t0") : "\tn/a"; };
  auto time = [&](const std::optional<TimeNs>& t) {
    number(t ? std::optional<double>(seconds_from_ns(*t - t0)) : std::nullopt, "\t%.6f");
  };
  if (x.device_time) {
    // The device's own clock: its value, not relative to the session start.
    number(
        s.device_time_ns ? std::optional<double>(seconds_from_ns(*s.device_time_ns)) : std::nullopt,
        "\t%.6f");
  }
  if (x.arrival_time) time(s.arrival_time_ns);
  if (x.orientation) {
    for (int k = 0; k < 4; ++k) {
      number(s.orientation && s.valid ? std::optional<double>((*s.orientation)[k]) : std::nullopt,
             "\t%.7f");
    }
  }
  if (x.pressure) number(s.pressure, "\t%.5f");
  if (x.tilt) {
    for (int k = 0; k < 2; ++k) {
      number(s.tilt ? std::optional<double>((*s.tilt)[k]) : std::nullopt, "\t%.2f");
    }
  }
  if (x.tip) flag(s.tip);
  if (x.in_range) flag(s.in_range);
  if (x.touch) flag(s.touch);
  if (x.quality) number(s.quality, "\t%.6g");
  if (x.capture_position) {
    for (int k = 0; k < 3; ++k) {
      number(s.capture_position_m && s.valid ? std::optional<double>((*s.capture_position_m)[k])
                                             : std::nullopt,
             "\t%.7f");
    }
  }
  return row + "\n";
}

std::string event_row(const TargetEvent& e) {
  std::string row = format("%.6f\t%.6f\ttarget\t%.6f\t%.6f\t%.2f\t%.2f\t", e.onset_s, e.duration_s,
                           e.x_m, e.y_m, e.px_x, e.px_y);
  row += e.frame ? std::to_string(*e.frame) : "n/a";
  if (!e.block.empty()) {
    row += '\t';
    row += e.block;
    row += '\t';
    row += std::to_string(e.trial);
    row += e.practice ? "\t1" : "\t0";
  }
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
