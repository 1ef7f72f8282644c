// The options a driver declares once (name, type, unit, default, range, help): parsing, range
// errors and `chaserig devices` all come from the declaration, so they cannot disagree.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/device_uri.hpp"

namespace chaserig::acquisition {

enum class OptionType { Number, Integer, Choice, Text };

struct DeviceOption {
  std::string name;
  OptionType type = OptionType::Number;
  std::string unit;                     // "Hz", "mm", "s"; empty for none
  std::optional<std::string> fallback;  // the value used when absent; nullopt: none, or see help
  std::string default_note;  // how the default reads in `chaserig devices` when not a value
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // Choice: the allowed values, the first the default
  std::string help;
};

DeviceOption number_option(std::string name, double fallback, double min, double max,
                           std::string unit, std::string help);
DeviceOption integer_option(std::string name, std::optional<std::int64_t> fallback,
                            std::int64_t min, std::int64_t max, std::string help);
DeviceOption choice_option(std::string name, std::vector<std::string> choices, std::string help);
DeviceOption text_option(std::string name, std::optional<std::string> fallback, std::string help);

// One line for `chaserig devices`: "rate: number, Hz, 1 to 10000, default 240. sampling rate".
std::string describe(const DeviceOption& option);

// A URI's options checked against a declaration: every given option must be declared and of its
// type and range (std::invalid_argument naming the URI and option otherwise); absent ones take
// their declared default.
class DeviceOptions {
 public:
  DeviceOptions(const DeviceUri& uri, const std::vector<DeviceOption>& declared);

  bool given(const std::string& name) const { return given_.count(name) != 0; }
  double number(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  std::string text(const std::string& name) const;  // Text and Choice options
  // The value when given, else nullopt (for options whose default depends on the run).
  std::optional<std::int64_t> given_integer(const std::string& name) const;
  std::optional<std::string> given_text(const std::string& name) const;
  // The given options that `declared` also declares, checked against it (for a driver that
  // wraps another, as fault: wraps sim:).
  DeviceOptions restricted_to(const std::vector<DeviceOption>& declared) const;

 private:
  const DeviceOption& declared(const std::string& name) const;
  std::string value_or_default(const std::string& name) const;

  std::string uri_;
  std::vector<DeviceOption> declared_;
  std::map<std::string, std::string> given_;
};

}  // namespace chaserig::acquisition
