// What a driver gives the registry: its URI scheme, declared options, a factory and a way to find
// plugged-in devices. Each driver folder has one public function returning its DeviceScheme.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/device_options.hpp"
#include "acquisition/device_uri.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition {

// A device plugged in now, as `chaserig devices` lists it.
struct FoundDevice {
  std::string uri;
  std::string description;  // what it is and where (product, node), or why it cannot be used
  bool usable = true;       // false: present, but this driver cannot record from it
};

struct DeviceScheme {
  std::string scheme;
  std::string summary;
  std::string example;
  std::vector<DeviceOption> options;
  // Called with options already checked against the declaration.
  std::function<std::unique_ptr<Source>(const DeviceUri&, const DeviceOptions&,
                                        const SourceContext&)>
      open;
  std::function<std::vector<FoundDevice>()> discover;  // devices found now (unset: none to find)
  // True when the device follows the world's time (live hardware, a real-time replay): the run
  // then uses the steady clock; otherwise a manual clock lets it run as fast as it can.
  std::function<bool(const DeviceUri&, const DeviceOptions&)> paced_by_world;
  // Drivers with a raw capture format: whether a file is one of theirs (by its first bytes), and
  // a source that replays it through the driver's own parser. `replay:FILE` routes there.
  std::function<bool(const std::filesystem::path&)> reads_raw;
  std::function<std::unique_ptr<Source>(const std::filesystem::path&, const DeviceOptions&,
                                        const SourceContext&)>
      open_raw;
  // True when `SCHEME:RAW_FILE?options` re-runs one of its raw captures with other options (a
  // camera's video through another detector): what `chaserig retrack` does.
  bool reopens_raw = false;
  // `chaserig recover`: finishes what the driver left of a killed session (the simulator's
  // ground truth in parts); returns the files it completed.
  std::function<std::vector<std::filesystem::path>(const SessionPaths&)> recover;
};

}  // namespace chaserig::acquisition
