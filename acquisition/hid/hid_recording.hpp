// The hid-recorder text format (hid-tools' hid-recorder writes it, libinput's tools read it):
// `# comments`, `N: name`, `I: bus vid pid` (hex), `R: LEN BYTES` (the report descriptor) and
// `E: SECONDS.MICROS LEN BYTES` events, times relative to the recording's start.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace chaserig::acquisition::hid {

struct DeviceIdentity {
  std::string name;
  std::string phys;
  std::uint32_t bus = 3;  // BUS_USB
  std::uint16_t vid = 0, pid = 0;
  std::vector<std::uint8_t> descriptor;
};

struct RecordedReport {
  std::int64_t time_us = 0;  // since the recording's start
  std::vector<std::uint8_t> bytes;
};

struct Recording {
  DeviceIdentity device;
  // `# ChaseRig: key=value ...` comment lines: the options the recording was made with.
  std::map<std::string, std::string> chaserig;
  std::vector<RecordedReport> reports;
};

// True when the file starts like a hid-recorder file (comments then `N:`, `I:`, `R:`, `D:`, `P:`).
bool looks_like_recording(const std::filesystem::path& path);

// Throws chaserig::InputError naming the file and line for a malformed header, descriptor or
// event line, or a file with no `R:` before its first event.
Recording read_recording(const std::filesystem::path& path);

// Appends a recording as it happens: header at open, one `E:` line per report, each handed to
// the kernel at once (a killed run keeps what arrived). Throws chaserig::OutputError.
class RecordingWriter {
 public:
  RecordingWriter(const std::filesystem::path& path, const DeviceIdentity& device,
                  const std::map<std::string, std::string>& chaserig);
  void write(std::int64_t time_us, std::span<const std::uint8_t> bytes);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::string line_;
};

}  // namespace chaserig::acquisition::hid
