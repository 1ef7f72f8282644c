// Writing C3D: a little-endian byte buffer, the group and parameter records of the parameter
// section, and the 512-byte block arithmetic that ties the header to the sections.
#include "experiments/c3d_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace chaserig::experiments {

namespace {

static_assert(std::endian::native == std::endian::little, "C3D is written in Intel byte order");
constexpr std::size_t kBlock = 512;

class Bytes {
 public:
  void i8(int v) { s_.push_back(static_cast<char>(static_cast<std::int8_t>(v))); }
  void u8(unsigned v) { s_.push_back(static_cast<char>(static_cast<std::uint8_t>(v))); }
  void i16(int v) { raw(static_cast<std::int16_t>(v)); }
  void f32(double v) { raw(static_cast<float>(v)); }
  void text(const std::string& t) { s_ += t; }
  void pad_to_block() { s_.resize((s_.size() + kBlock - 1) / kBlock * kBlock, '\0'); }
  std::string& str() { return s_; }

 private:
  template <typename T>
  void raw(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s_.append(b, sizeof(T));
  }
  std::string s_;
};

// One parameter: its type (-1 char, 2 int16, 4 float), dimensions and little-endian data.
struct Param {
  std::string name, description;
  int type = 2;
  std::vector<int> dims;
  std::string data;
};

struct Group {
  std::string name, description;
  std::vector<Param> params;
};

Param int16_param(const std::string& name, const std::vector<int>& values, bool scalar,
                  const std::string& description) {
  Bytes b;
  for (int v : values) b.i16(v);
  return {name, description, 2,
          scalar ? std::vector<int>{} : std::vector<int>{static_cast<int>(values.size())}, b.str()};
}

Param float_param(const std::string& name, const std::vector<double>& values, std::vector<int> dims,
                  const std::string& description) {
  Bytes b;
  for (double v : values) b.f32(v);
  return {name, description, 4, std::move(dims), b.str()};
}

// Strings padded to the longest: a char array of dimensions (length, count).
Param strings_param(const std::string& name, const std::vector<std::string>& values,
                    const std::string& description) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string data;
  for (const auto& v : values) data += v + std::string(width - v.size(), ' ');
  return {name, description, -1, {static_cast<int>(width), static_cast<int>(values.size())}, data};
}

Param string_param(const std::string& name, const std::string& value,
                   const std::string& description) {
  return {name, description, -1, {static_cast<int>(value.size())}, value};
}

// Group records (negative id) then their parameters (positive id); every record's offset word
// points past its own end, except the last's, which is 0.
std::string parameter_records(const std::vector<Group>& groups) {
  std::vector<std::string> records;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int id = static_cast<int>(g) + 1;
    Bytes r;
    r.i8(static_cast<int>(groups[g].name.size()));
    r.i8(-id);
    r.text(groups[g].name);
    r.i16(static_cast<int>(3 + groups[g].description.size()));
    r.u8(static_cast<unsigned>(groups[g].description.size()));
    r.text(groups[g].description);
    records.push_back(r.str());
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const Param& p : groups[g].params) {
      for (int d : p.dims) {
        if (d < 0 || d > 255) throw std::logic_error("C3D dimension over 255: " + p.name);
      }
      const std::size_t offset =
          2 + 1 + 1 + p.dims.size() + p.data.size() + 1 + p.description.size();
      if (offset > 32767) throw std::logic_error("C3D parameter too large: " + p.name);
      Bytes r;
      r.i8(static_cast<int>(p.name.size()));
      r.i8(static_cast<int>(g) + 1);
      r.text(p.name);
      r.i16(static_cast<int>(offset));
      r.i8(p.type);
      r.u8(static_cast<unsigned>(p.dims.size()));
      for (int d : p.dims) r.u8(static_cast<unsigned>(d));
      r.text(p.data);
      r.u8(static_cast<unsigned>(p.description.size()));
      r.text(p.description);
      records.push_back(r.str());
    }
  }
  // The last record ends the section: its offset word (after the name) is zeroed.
  std::string& last = records.back();
  const auto name_length = static_cast<std::size_t>(std::abs(static_cast<std::int8_t>(last[0])));
  last[2 + name_length] = 0;
  last[3 + name_length] = 0;
  std::string all;
  for (const auto& r : records) all += r;
  return all;
}

// EVENT's arrays, 255 events a parameter (TIMES, TIMES2, ...).
void add_events(Group& event, const std::vector<acquisition::TargetEvent>& targets) {
  event.params.push_back(
      int16_param("USED", {static_cast<int>(targets.size())}, true, "Number of events"));
  for (std::size_t first = 0, part = 1; first < targets.size() || part == 1; first += 255, ++part) {
    const std::size_t end = std::min(targets.size(), first + 255);
    const std::string suffix = part == 1 ? "" : std::to_string(part);
    std::vector<double> times;
    std::vector<std::string> labels, contexts, descriptions;
    for (std::size_t i = first; i < end; ++i) {
      const double minutes = std::floor(targets[i].onset_s / 60.0);
      times.push_back(minutes);
      times.push_back(targets[i].onset_s - 60.0 * minutes);
      labels.push_back("Target");
      contexts.push_back("General");
      char d[96];
      std::snprintf(d, sizeof d, "target %d shown at x %.1f mm, y %.1f mm (screen frame)",
                    targets[i].index, 1e3 * targets[i].x_m, 1e3 * targets[i].y_m);
      descriptions.push_back(d);
    }
    const int n = static_cast<int>(end - first);
    event.params.push_back(float_param("TIMES" + suffix, times, {2, n},
                                       "Event times: minutes, seconds from the first frame"));
    event.params.push_back(strings_param("LABELS" + suffix, labels, "Event labels"));
    event.params.push_back(strings_param("CONTEXTS" + suffix, contexts, "Event contexts"));
    event.params.push_back(
        strings_param("DESCRIPTIONS" + suffix, descriptions, "What each event is"));
    if (targets.empty()) break;
  }
}

}  // namespace

std::string c3d_bytes(const ResampledPath& path,
                      const std::vector<acquisition::TargetEvent>& targets) {
  const std::size_t frames = path.frames();
  if (frames == 0) throw std::invalid_argument("C3D of a session without samples");
  double max_mm = 0.0;
  for (std::size_t k = 0; k < frames; ++k) {
    if (!path.valid[k]) continue;
    for (double x : path.position_m[k]) max_mm = std::max(max_mm, std::abs(1e3 * x));
  }
  // Its magnitude scales residuals (the maximum coordinate over 32000, as an integer file would
  // have it); its sign says the data are floats.
  const double scale = -std::max(max_mm / 32000.0, 1e-3);
  const std::vector<int> end_field = {static_cast<int>(frames & 0xFFFF),
                                      static_cast<int>(frames >> 16)};

  std::vector<Group> groups(5);
  groups[0] = {"POINT", "3-D point data", {}};
  groups[1] = {"ANALOG", "Analog data: none", {}};
  groups[2] = {"EVENT", "Target onsets", {}};
  groups[3] = {"TRIAL", "Frame range as 32-bit numbers", {}};
  groups[4] = {"MANUFACTURER", "The software that wrote this file", {}};
  auto& point = groups[0].params;
  point.push_back(int16_param("USED", {1}, true, "Number of 3-D points"));
  if (frames <= 0xFFFF) {
    point.push_back(int16_param("FRAMES", {static_cast<int>(static_cast<std::int16_t>(frames))},
                                true, "Number of frames (unsigned)"));
  } else {
    point.push_back(float_param("FRAMES", {static_cast<double>(frames)}, {}, "Number of frames"));
  }
  point.push_back(strings_param("LABELS", {"FINGERTIP"}, "Point labels"));
  point.push_back(
      strings_param("DESCRIPTIONS", {"Index fingertip, screen frame"}, "Point descriptions"));
  point.push_back(string_param("UNITS", "mm", "Units of the coordinates"));
  point.push_back(float_param("RATE", {path.rate_hz}, {}, "Frames per second"));
  point.push_back(float_param("SCALE", {scale}, {}, "Negative: floating-point data"));
  const std::size_t data_start_index = point.size();
  point.push_back(int16_param("DATA_START", {0}, true, "First block of the data section"));
  point.push_back(string_param("X_SCREEN", "+X", "Screen frame x: right"));
  point.push_back(string_param("Y_SCREEN", "+Y", "Screen frame y: up"));
  groups[1].params.push_back(int16_param("USED", {0}, true, "Number of analog channels"));
  groups[1].params.push_back(float_param("RATE", {0.0}, {}, "Analog samples per second"));
  add_events(groups[2], targets);
  groups[3].params.push_back(int16_param("ACTUAL_START_FIELD", {1, 0}, false, ""));
  groups[3].params.push_back(int16_param("ACTUAL_END_FIELD", end_field, false, ""));
  groups[4].params.push_back(string_param("COMPANY", "ChaseRig", ""));
  groups[4].params.push_back(string_param("SOFTWARE", "chaserig export", ""));
  groups[4].params.push_back(string_param("VERSION_LABEL", "0.1.0", ""));

  // The section's size does not depend on DATA_START's value, so measure, then fill it in.
  const std::size_t blocks = (4 + parameter_records(groups).size() + kBlock - 1) / kBlock;
  if (blocks > 255) throw std::logic_error("C3D parameter section over 255 blocks");
  const int data_start = static_cast<int>(2 + blocks);
  groups[0].params[data_start_index] =
      int16_param("DATA_START", {data_start}, true, "First block of the data section");

  Bytes f;
  // Header, words 1-256.
  f.u8(2);
  f.u8(0x50);
  f.i16(1);  // points
  f.i16(0);  // analog measurements per frame
  f.i16(1);  // first frame
  f.i16(static_cast<std::int16_t>(std::min<std::size_t>(frames, 0xFFFF)));  // last (unsigned)
  f.i16(0);                                                                 // max gap
  f.f32(scale);
  f.i16(data_start);
  f.i16(0);  // analog samples per frame
  f.f32(path.rate_hz);
  for (int w = 13; w <= 147; ++w) f.i16(0);
  f.i16(0);      // 148: no label and range section
  f.i16(0);      // 149
  f.i16(12345);  // 150: 4-character event labels
  f.i16(0);      // 151: header events (EVENT holds them all)
  f.pad_to_block();
  // Parameter section.
  f.u8(1);
  f.u8(0x50);
  f.u8(static_cast<unsigned>(blocks));
  f.u8(84);  // Intel
  f.text(parameter_records(groups));
  f.pad_to_block();
  if (f.str().size() != (static_cast<std::size_t>(data_start) - 1) * kBlock) {
    throw std::logic_error("C3D data does not start at DATA_START");
  }
  for (std::size_t k = 0; k < frames; ++k) {
    const bool ok = path.valid[k];
    for (double x : path.position_m[k]) f.f32(ok ? 1e3 * x : 0.0);
    f.f32(ok ? 0.0 : -1.0);
  }
  f.pad_to_block();
  return std::move(f.str());
}

}  // namespace chaserig::experiments
