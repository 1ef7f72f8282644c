// Reading and writing hid-recorder files, strictly for the header and descriptor (a bad one
// names its file and line) and the event lines.
#include "acquisition/hid/hid_recording.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::hid {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

template <typename T>
bool parse_number(const std::string& s, T& out, int base) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return ec == std::errc() && end == s.data() + s.size();
}

// `LEN B0 B1 ...` starting at words[first]: LEN decimal, the bytes two hex digits each.
bool parse_bytes(const std::vector<std::string>& w, std::size_t first,
                 std::vector<std::uint8_t>& out) {
  std::size_t len = 0;
  if (w.size() <= first || !parse_number(w[first], len, 10)) return false;
  if (w.size() - first - 1 != len) return false;
  out.clear();
  for (std::size_t i = first + 1; i < w.size(); ++i) {
    unsigned v = 0;
    if (w[i].size() != 2 || !parse_number(w[i], v, 16)) return false;
    out.push_back(static_cast<std::uint8_t>(v));
  }
  return true;
}

bool parse_time_us(const std::string& s, std::int64_t& us) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || s.size() - dot - 1 != 6) return false;
  std::int64_t sec = 0, micro = 0;
  if (!parse_number(s.substr(0, dot), sec, 10) || !parse_number(s.substr(dot + 1), micro, 10)) {
    return false;
  }
  if (sec < 0 || micro < 0) return false;
  us = sec * 1'000'000 + micro;
  return true;
}

}  // namespace

bool looks_like_recording(const fs::path& path) {
  if (path.extension() == ".hid") return true;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  // The first 4 KiB decide, so a huge or endless file costs nothing.
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::istringstream lines(head);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    return line.size() >= 2 && line[1] == ':' &&
           std::string("NIRDP").find(line[0]) != std::string::npos;
  }
  return false;
}

Recording read_recording(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the hid-recorder file");
  Recording rec;
  bool have_descriptor = false;
  std::size_t number = 0;
  auto refuse = [&](const std::string& what) {
    throw InputError(path.string() + ":" + std::to_string(number) + ": " + what);
  };
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::string tag = "# ChaseRig:";
      if (line.rfind(tag, 0) == 0) {
        for (const auto& kv : words(line.substr(tag.size()))) {
          const auto eq = kv.find('=');
          if (eq != std::string::npos) rec.chaserig[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
      }
      continue;
    }
    if (line.size() < 2 || line[1] != ':') refuse("not a hid-recorder line: '" + line + "'");
    const auto w = words(line.substr(2));
    switch (line[0]) {
      case 'N':
        rec.device.name = line.size() > 3 ? line.substr(3) : "";
        break;
      case 'P':
        rec.device.phys = line.size() > 3 ? line.substr(3) : "";
        break;
      case 'D':  // the device number of a multi-device recording: ours hold one device
        break;
      case 'I': {
        unsigned bus = 0, vid = 0, pid = 0;
        if (w.size() != 3 || !parse_number(w[0], bus, 16) || !parse_number(w[1], vid, 16) ||
            !parse_number(w[2], pid, 16) || vid > 0xFFFF || pid > 0xFFFF) {
          refuse("'I:' needs 'bus vid pid' in hexadecimal");
        }
        rec.device.bus = bus;
        rec.device.vid = static_cast<std::uint16_t>(vid);
        rec.device.pid = static_cast<std::uint16_t>(pid);
        break;
      }
      case 'R':
        if (have_descriptor) refuse("a second 'R:' (one device per recording)");
        if (!parse_bytes(w, 0, rec.device.descriptor) || rec.device.descriptor.empty()) {
          refuse("'R:' needs 'LEN' and LEN bytes in hexadecimal");
        }
        have_descriptor = true;
        break;
      case 'E': {
        if (!have_descriptor) refuse("an event before the 'R:' descriptor");
        RecordedReport r;
        if (w.size() < 2 || !parse_time_us(w[0], r.time_us) || !parse_bytes(w, 1, r.bytes)) {
          refuse("'E:' needs 'SECONDS.MICROS LEN' and LEN bytes in hexadecimal");
        }
        if (!rec.reports.empty() && r.time_us < rec.reports.back().time_us) {
          refuse("event time goes backwards");
        }
        rec.reports.push_back(std::move(r));
        break;
      }
      default:
        refuse(std::string("unknown line type '") + line[0] + ":'");
    }
  }
  if (!have_descriptor) {
    throw InputError(path.string() + ": no 'R:' report descriptor (not a hid-recorder file?)");
  }
  return rec;
}

RecordingWriter::RecordingWriter(const fs::path& path, const DeviceIdentity& device,
                                 const std::map<std::string, std::string>& chaserig)
    : path_(path) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (fs::exists(path)) throw OutputError(path.string() + ": raw capture exists already");
  out_.open(path, std::ios::out | std::ios::trunc);
  if (!out_) throw OutputError(path.string() + ": cannot write the raw HID capture");
  out_ << "# ChaseRig raw HID capture, hid-recorder format (hid-tools, libinput)\n";
  if (!chaserig.empty()) {
    out_ << "# ChaseRig:";
    for (const auto& [k, v] : chaserig) out_ << ' ' << k << '=' << v;
    out_ << '\n';
  }
  char buf[64];
  out_ << "D: 0\n";
  out_ << "N: " << device.name << '\n';
  if (!device.phys.empty()) out_ << "P: " << device.phys << '\n';
  std::snprintf(buf, sizeof buf, "I: %x %04x %04x\n", device.bus, device.vid, device.pid);
  out_ << buf;
  out_ << "R: " << device.descriptor.size();
  for (auto b : device.descriptor) {
    std::snprintf(buf, sizeof buf, " %02x", b);
    out_ << buf;
  }
  out_ << '\n' << std::flush;
  if (!out_) throw OutputError(path.string() + ": cannot write the raw HID capture");
}

void RecordingWriter::write(std::int64_t time_us, std::span<const std::uint8_t> bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  char head[48];
  const int n = std::snprintf(head, sizeof head, "E: %06lld.%06lld %zu",
                              static_cast<long long>(time_us / 1'000'000),
                              static_cast<long long>(time_us % 1'000'000), bytes.size());
  line_.assign(head, static_cast<std::size_t>(n));
  for (auto b : bytes) {
    line_ += ' ';
    line_ += kHex[b >> 4];
    line_ += kHex[b & 15];
  }
  line_ += '\n';
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  out_.flush();
  if (!out_) throw OutputError(path_.string() + ": cannot write the raw HID capture");
}

}  // namespace chaserig::acquisition::hid
