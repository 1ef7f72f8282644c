// The device registry: one explicit list of built-in URI schemes, each with its options, a
// factory and a way to find plugged-in devices. Adding a device is one folder and one line here.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "acquisition/device_uri.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition {

struct DeviceOption {
  std::string name;
  std::string default_value;
  std::string help;
};

struct DeviceScheme {
  std::string scheme;
  std::string summary;
  std::string example;
  std::vector<DeviceOption> options;
  std::function<std::unique_ptr<Source>(const DeviceUri&, const SourceContext&)> open;
  std::function<std::vector<std::string>()> discover;  // URIs of devices found now
  // True when the device follows the world's time (live hardware, a real-time replay): the run
  // then uses the steady clock; otherwise a manual clock lets it run as fast as it can.
  std::function<bool(const DeviceUri&)> paced_by_world;
};

const std::vector<DeviceScheme>& builtin_schemes();

// Opens `uri` with its scheme's driver; throws std::invalid_argument for an unknown scheme or a
// bad option, naming both.
std::unique_ptr<Source> open_source(const std::string& uri, const SourceContext& context);

// The scheme of `uri`, or std::invalid_argument naming the built-in ones.
const DeviceScheme& find_scheme(const DeviceUri& uri);
// find_scheme, and std::invalid_argument naming any option the scheme does not know.
const DeviceScheme& checked_scheme(const DeviceUri& uri);
std::vector<std::string> option_names(const DeviceScheme& scheme);

}  // namespace chaserig::acquisition
