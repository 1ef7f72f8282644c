// The list of built-in device drivers, and opening a URI through it.
#include "acquisition/registry.hpp"

#include <stdexcept>

#include "acquisition/camera/camera_source.hpp"
#include "acquisition/fault/fault_source.hpp"
#include "acquisition/hid/hid_source.hpp"
#include "acquisition/natnet/natnet_source.hpp"
#include "acquisition/replay/replay_source.hpp"
#include "acquisition/sim/sim_source.hpp"
#include "acquisition/stereo/stereo_source.hpp"

namespace chaserig::acquisition {

const std::vector<DeviceScheme>& builtin_schemes() {
  static const std::vector<DeviceScheme> schemes = {
      sim_scheme(),    replay_scheme(), fault_scheme(),  hid_scheme(),
      natnet_scheme(), camera_scheme(), stereo_scheme(),
  };
  return schemes;
}

const DeviceScheme& find_scheme(const DeviceUri& uri) {
  std::string known;
  for (const auto& s : builtin_schemes()) {
    if (s.scheme == uri.scheme()) return s;
    known += (known.empty() ? "" : ", ") + s.scheme + ":";
  }
  throw std::invalid_argument("device '" + uri.text() + "': unknown scheme '" + uri.scheme() +
                              ":' (built in: " + known + "; see chaserig devices)");
}

ResolvedDevice resolve_device(const std::string& text) {
  DeviceUri uri = DeviceUri::parse(text);
  const DeviceScheme& scheme = find_scheme(uri);
  DeviceOptions options(uri, scheme.options);
  ResolvedDevice device{std::move(uri), &scheme, std::move(options)};
  // A replay of a raw capture runs through the parser of the driver that wrote it.
  if (scheme.scheme == "replay" && !device.uri.path().empty()) {
    for (const auto& s : builtin_schemes()) {
      if (s.reads_raw && s.reads_raw(device.uri.path())) device.raw_driver = &s;
    }
  }
  return device;
}

std::unique_ptr<Source> ResolvedDevice::open(const SourceContext& context) const {
  if (raw_driver) return raw_driver->open_raw(uri.path(), options, context);
  return scheme->open(uri, options, context);
}

std::unique_ptr<Source> open_source(const std::string& text, const SourceContext& context) {
  return resolve_device(text).open(context);
}

}  // namespace chaserig::acquisition
