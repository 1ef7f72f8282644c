// A C3D reader written for the tests from C3D.org's specification, independent of the writer:
// the header's words, every group and parameter record by name, and the float 3-D point data.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace chaserig::testing_support {

struct C3dParameter {
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  std::string data;  // raw little-endian bytes
  std::string description;

  std::int16_t int16(std::size_t i = 0) const {
    std::int16_t v;
    std::memcpy(&v, data.data() + 2 * i, 2);
    return v;
  }
  float real(std::size_t i = 0) const {
    float v;
    std::memcpy(&v, data.data() + 4 * i, 4);
    return v;
  }
  // Element i of a char array (dims = width, count), trailing blanks removed.
  std::string text(std::size_t i = 0) const {
    const std::size_t width = dims.empty() ? data.size() : static_cast<std::size_t>(dims[0]);
    std::string s = data.substr(i * width, width);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  }
};

struct C3dFile {
  std::vector<std::int16_t> header_words;  // 256 words; word n of the spec is header_words[n-1]
  float header_scale = 0.0f;
  float header_rate = 0.0f;
  int parameter_blocks = 0;
  int processor_type = 0;
  std::map<std::string, std::string> group_descriptions;
  std::map<std::string, C3dParameter> parameters;  // "GROUP:NAME"
  std::string bytes;

  const C3dParameter& at(const std::string& name) const {
    const auto it = parameters.find(name);
    if (it == parameters.end()) throw std::runtime_error("no parameter " + name);
    return it->second;
  }
  // The 4 floats (X, Y, Z, residual word) of point p in frame k (0-based), with `points` per frame.
  std::vector<float> point(std::size_t k, std::size_t p, std::size_t points) const {
    const std::size_t start = (static_cast<std::size_t>(at("POINT:DATA_START").int16()) - 1) * 512;
    std::vector<float> v(4);
    std::memcpy(v.data(), bytes.data() + start + (k * points + p) * 16, 16);
    return v;
  }
};

inline C3dFile read_c3d(const std::string& bytes) {
  C3dFile f;
  f.bytes = bytes;
  if (bytes.size() < 1024) throw std::runtime_error("shorter than a header and a parameter block");
  f.header_words.resize(256);
  std::memcpy(f.header_words.data(), bytes.data(), 512);
  std::memcpy(&f.header_scale, bytes.data() + 12, 4);  // words 7-8
  std::memcpy(&f.header_rate, bytes.data() + 20, 4);   // words 11-12
  const std::size_t section = (static_cast<unsigned char>(bytes[0]) - 1) * 512;
  f.parameter_blocks = static_cast<unsigned char>(bytes[section + 2]);
  f.processor_type = static_cast<unsigned char>(bytes[section + 3]);
  if (f.processor_type != 84) throw std::runtime_error("this reader reads Intel files only");
  std::map<int, std::string> groups;
  std::vector<std::pair<int, std::pair<std::string, C3dParameter>>> pending;
  std::size_t at = section + 4;
  const std::size_t end = section + static_cast<std::size_t>(f.parameter_blocks) * 512;
  while (at + 2 < end) {
    const int name_length = std::abs(static_cast<std::int8_t>(bytes[at]));
    if (name_length == 0) break;
    const int id = static_cast<std::int8_t>(bytes[at + 1]);
    const std::string name = bytes.substr(at + 2, static_cast<std::size_t>(name_length));
    const std::size_t offset_at = at + 2 + static_cast<std::size_t>(name_length);
    std::int16_t offset;
    std::memcpy(&offset, bytes.data() + offset_at, 2);
    std::size_t q = offset_at + 2;
    if (id < 0) {
      const auto desc_length = static_cast<unsigned char>(bytes[q]);
      f.group_descriptions[name] = bytes.substr(q + 1, desc_length);
      groups[-id] = name;
    } else {
      C3dParameter p;
      p.type = static_cast<std::int8_t>(bytes[q++]);
      const int ndims = static_cast<unsigned char>(bytes[q++]);
      std::size_t count = 1;
      for (int d = 0; d < ndims; ++d) {
        p.dims.push_back(static_cast<unsigned char>(bytes[q++]));
        count *= static_cast<std::size_t>(p.dims.back());
      }
      const std::size_t data_bytes = count * static_cast<std::size_t>(std::abs(p.type));
      p.data = bytes.substr(q, data_bytes);
      q += data_bytes;
      const auto desc_length = static_cast<unsigned char>(bytes[q]);
      p.description = bytes.substr(q + 1, desc_length);
      pending.push_back({id, {name, p}});
    }
    if (offset == 0) break;  // the last record
    at = offset_at + static_cast<std::size_t>(offset);
  }
  for (auto& [id, named] : pending) {
    f.parameters[groups.at(id) + ":" + named.first] = named.second;
  }
  return f;
}

}  // namespace chaserig::testing_support
