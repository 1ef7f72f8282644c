// The project's error kinds, thrown at the edges (file parsing, options, output) and mapped to
// exit codes in one place (experiments/main.cpp). Each message names what failed and where.
#pragma once

#include <stdexcept>
#include <string>

namespace chaserig {

// Input that cannot be used: a malformed or unreadable file, an option value, device data.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Output that cannot be written: a full disk, a read-only folder, a session that already exists.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A device that cannot be opened or failed while in use.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace chaserig
