// The device registry: one explicit list of the built-in drivers (registry.cpp, one line each),
// and opening a URI through it. Adding a device is one folder and one line there.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

const std::vector<DeviceScheme>& builtin_schemes();

// The scheme of `uri`, or std::invalid_argument naming the built-in ones.
const DeviceScheme& find_scheme(const DeviceUri& uri);

// A URI resolved against the registry, its options checked against the scheme's declaration.
struct ResolvedDevice {
  DeviceUri uri;
  const DeviceScheme* scheme;
  DeviceOptions options;
  // For `replay:` of a raw capture: the driver whose parser reads it.
  const DeviceScheme* raw_driver = nullptr;
  bool paced_by_world() const { return scheme->paced_by_world(uri, options); }
  std::unique_ptr<Source> open(const SourceContext& context) const;
};

// Throws std::invalid_argument for a malformed URI, an unknown scheme or a bad option.
ResolvedDevice resolve_device(const std::string& uri);

// Opens `uri` with its scheme's driver (resolve_device, then open).
std::unique_ptr<Source> open_source(const std::string& uri, const SourceContext& context);

}  // namespace chaserig::acquisition
