// Session reading with column lookup by name and line-numbered errors.
// A last line without its newline is an interrupted write: dropped with a warning, not an error.
#include "acquisition/dataset/session_reader.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "acquisition/dataset/file_io.hpp"
#include "fitting/core/delimited_text.hpp"

namespace chaserig::acquisition {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, std::size_t line, const std::string& what) {
  throw line_error(path, line, what);
}

std::size_t column_of(const std::vector<std::string>& names, const std::string& name,
                      const fs::path& path) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  throw std::runtime_error(path.string() + ": no column '" + name + "'");
}

}  // namespace

std::vector<Channel> read_channels(const fs::path& path) {
  const TextLines file = read_lines(path);
  if (file.lines.empty()) throw std::runtime_error(path.string() + ": empty channels file");
  const auto header = split_fields(file.lines[0], Delimiter::kTab);
  const std::size_t name = column_of(header, "name", path);
  const std::size_t type = column_of(header, "type", path);
  const std::size_t units = column_of(header, "units", path);
  std::vector<Channel> channels;
  for (std::size_t i = 1; i < file.lines.size(); ++i) {
    if (file.lines[i].empty()) continue;
    const auto f = split_fields(file.lines[i], Delimiter::kTab);
    if (f.size() != header.size()) {
      fail(path, i + 1,
           "expected " + std::to_string(header.size()) + " columns, got " +
               std::to_string(f.size()));
    }
    Channel c;
    c.name = f[name];
    c.type = f[type];
    c.units = f[units];
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == "component") c.component = f[k];
      if (header[k] == "tracked_point") c.tracked_point = f[k];
      if (header[k] == "reference_frame") c.reference_frame = f[k];
    }
    channels.push_back(c);
  }
  return channels;
}

MotionRecording read_motion(const fs::path& motion_tsv) {
  MotionRecording rec;
  rec.paths = paths_from_motion_tsv(motion_tsv);
  rec.channels = read_channels(rec.paths.channels_tsv());
  if (fs::exists(rec.paths.motion_json())) rec.sidecar = read_json_file(rec.paths.motion_json());

  std::vector<std::string> names;
  for (const auto& c : rec.channels) names.push_back(c.name);
  const fs::path& ch = rec.paths.channels_tsv();
  const std::size_t lat = column_of(names, "latency", ch);
  const std::array<std::size_t, 3> pos = {column_of(names, "finger_x", ch),
                                          column_of(names, "finger_y", ch),
                                          column_of(names, "finger_z", ch)};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string& u = rec.channels[pos[k]].units;
    if (u != "m") {
      throw std::runtime_error(ch.string() + ": channel '" + names[pos[k]] + "' has units '" + u +
                               "', expected m");
    }
  }

  if (const auto frame = position_frame_from_string(rec.channels[pos[0]].reference_frame)) {
    rec.position_frame = *frame;
  }
  // Extra channels this reader knows, by name; the declaration is rebuilt from what is present.
  std::vector<std::pair<std::size_t, std::vector<double>*>> extra_columns;
  {
    SampleChannels all;
    all.device_time = all.arrival_time = all.orientation = all.pressure = all.tilt = all.tip = true;
    all.in_range = all.touch = all.quality = all.capture_position = true;
    const std::vector<Channel> known = session_channels(all);
    for (std::size_t j = 4; j < known.size(); ++j) {  // after latency and finger_x/y/z
      const std::string& n = known[j].name;
      for (std::size_t k = 0; k < rec.channels.size(); ++k) {
        if (rec.channels[k].name != n) continue;
        SampleChannels& x = rec.extra_channels;
        x.device_time |= n == "device_time";
        x.arrival_time |= n == "arrival_time";
        x.orientation |= n.rfind("finger_quat_", 0) == 0;
        x.pressure |= n == "finger_pressure";
        if (n == "finger_tilt_x") {
          x.tilt = true;
          x.tilt_units = rec.channels[k].units;
        }
        x.tip |= n == "finger_tip";
        x.in_range |= n == "finger_in_range";
        x.touch |= n == "finger_touch";
        if (n == "finger_quality") {
          x.quality = true;
          x.quality_units = rec.channels[k].units;
        }
        x.capture_position |= n.rfind("capture_", 0) == 0;
        rec.extra[n];
      }
    }
    for (auto& [n, column] : rec.extra) {
      extra_columns.emplace_back(column_of(names, n, ch), &column);
    }
  }

  // Streamed through one line buffer and one field list: an hour's file is never held whole, and
  // a row costs no allocation beyond the columns' own growth.
  LineReader file(motion_tsv);
  std::vector<std::string_view> f;
  std::vector<double> extras(extra_columns.size());
  const auto bad = [&](std::string_view what, std::string_view value, const std::string& column) {
    std::string why(what);
    why += " '";
    why += value;
    why += "'";
    if (!column.empty()) {
      why += " in column ";
      why += column;
    }
    fail(motion_tsv, file.line_number(), why);
  };
  // The columns are sized once from the first row's length: grown by doubling, an hour's columns
  // were copied and their pages first touched again at every step (a third of reading them).
  bool sized = false;
  for (std::string_view line; file.next(line);) {
    if (line.empty()) continue;
    if (!sized) {
      sized = true;
      std::error_code ec;
      const auto bytes = fs::file_size(motion_tsv, ec);
      const std::size_t rows = ec ? 0 : static_cast<std::size_t>(bytes / (line.size() + 1)) * 9 / 8;
      rec.latency_s.reserve(rows);
      rec.finger_m.reserve(rows);
      rec.valid.reserve(rows);
      for (auto& column : extra_columns) column.second->reserve(rows);
    }
    split_fields(line, Delimiter::kTab, f);
    try {
      if (f.size() != names.size()) {
        fail(motion_tsv, file.line_number(),
             "expected " + std::to_string(names.size()) + " columns (as in channels.tsv), got " +
                 std::to_string(f.size()));
      }
      double t = 0.0;
      if (!parse_finite_double(f[lat], t)) bad("bad latency", f[lat], "");
      if (!rec.latency_s.empty() && t < rec.latency_s.back()) {
        std::string why = "latency goes backwards (";
        why += f[lat];
        why += " after " + std::to_string(rec.latency_s.back()) + ")";
        fail(motion_tsv, file.line_number(), why);
      }
      Vec3 p{};
      bool valid = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string_view v = f[pos[k]];
        if (v == "n/a") {
          valid = false;
        } else if (!parse_finite_double(v, p[k])) {
          bad("bad value", v, names[pos[k]]);
        }
      }
      for (std::size_t k = 0; k < extra_columns.size(); ++k) {
        const std::string_view v = f[extra_columns[k].first];
        extras[k] = std::nan("");
        if (v != "n/a" && !parse_finite_double(v, extras[k])) {
          bad("bad value", v, names[extra_columns[k].first]);
        }
      }
      for (std::size_t k = 0; k < extra_columns.size(); ++k) {
        extra_columns[k].second->push_back(extras[k]);
      }
      rec.latency_s.push_back(t);
      rec.finger_m.push_back(valid ? p : Vec3{});
      rec.valid.push_back(valid);
    } catch (const std::runtime_error& e) {
      if (!file.torn()) throw;
      rec.warnings.push_back(motion_tsv.string() + ":" + std::to_string(file.line_number()) +
                             ": truncated last row ignored (interrupted recording)");
    }
  }
  return rec;
}

std::vector<TargetEvent> read_events(const fs::path& path) {
  const TextLines file = read_lines(path);
  if (file.lines.empty()) throw std::runtime_error(path.string() + ": empty events file");
  const auto header = split_fields(file.lines[0], Delimiter::kTab);
  const std::size_t onset = column_of(header, "onset", path);
  const std::size_t duration = column_of(header, "duration", path);
  const std::size_t type = column_of(header, "trial_type", path);
  const std::size_t x = column_of(header, "target_x", path);
  const std::size_t y = column_of(header, "target_y", path);
  std::optional<std::size_t> px, py, frame, block, trial, practice;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "block") block = k;
    if (header[k] == "trial") trial = k;
    if (header[k] == "practice") practice = k;
    if (header[k] == "target_px_x") px = k;
    if (header[k] == "target_px_y") py = k;
    if (header[k] == "frame") frame = k;
  }
  std::vector<TargetEvent> events;
  for (std::size_t i = 1; i < file.lines.size(); ++i) {
    if (file.lines[i].empty()) continue;
    const bool truncated = i + 1 == file.lines.size() && !file.last_complete;
    const auto f = split_fields(file.lines[i], Delimiter::kTab);
    if (f.size() != header.size()) {
      if (truncated) break;
      fail(path, i + 1,
           "expected " + std::to_string(header.size()) + " columns, got " +
               std::to_string(f.size()));
    }
    if (f[type] != "target") continue;
    TargetEvent e;
    e.index = static_cast<int>(events.size());
    auto number = [&](std::size_t col, double& out) {
      if (!parse_finite_double(f[col], out)) {
        fail(path, i + 1, "bad value '" + f[col] + "' in column " + header[col]);
      }
    };
    number(onset, e.onset_s);
    if (f[duration] != "n/a") number(duration, e.duration_s);
    number(x, e.x_m);
    number(y, e.y_m);
    if (px && f[*px] != "n/a") number(*px, e.px_x);
    if (py && f[*py] != "n/a") number(*py, e.px_y);
    if (frame && f[*frame] != "n/a") {
      double v = 0;
      number(*frame, v);
      e.frame = static_cast<std::int64_t>(v);
    }
    if (block) e.block = f[*block];
    if (trial && f[*trial] != "n/a") {
      double v = 0;
      number(*trial, v);
      e.trial = static_cast<int>(v);
    }
    if (practice) e.practice = f[*practice] == "1";
    if (!events.empty() && e.onset_s < events.back().onset_s) {
      fail(path, i + 1, "onset goes backwards");
    }
    events.push_back(e);
  }
  return events;
}

}  // namespace chaserig::acquisition
