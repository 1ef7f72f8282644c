// The list of built-in device drivers, and opening a URI through it.
#include "acquisition/registry.hpp"

#include <stdexcept>

#include "acquisition/fault/fault_source.hpp"
#include "acquisition/replay/replay_source.hpp"
#include "acquisition/sim/sim_source.hpp"

namespace chaserig::acquisition {

const std::vector<DeviceScheme>& builtin_schemes() {
  static const std::vector<DeviceScheme> schemes = {
      sim_scheme(),
      replay_scheme(),
      fault_scheme(),
  };
  return schemes;
}

std::vector<std::string> option_names(const DeviceScheme& scheme) {
  std::vector<std::string> names;
  for (const auto& o : scheme.options) names.push_back(o.name);
  return names;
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

const DeviceScheme& checked_scheme(const DeviceUri& uri) {
  const DeviceScheme& scheme = find_scheme(uri);
  uri.check_known(option_names(scheme));
  return scheme;
}

std::unique_ptr<Source> open_source(const std::string& text, const SourceContext& context) {
  const DeviceUri uri = DeviceUri::parse(text);
  return checked_scheme(uri).open(uri, context);
}

}  // namespace chaserig::acquisition
