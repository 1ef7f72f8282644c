// The pull-based device interface every driver implements, and what a driver is told about the
// run it joins (clock, shown targets, where derivatives go). See DESIGN.md section 4.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "acquisition/sample.hpp"
#include "acquisition/target_feed.hpp"

namespace chaserig::acquisition {

struct SourceInfo {
  std::string uri;
  std::string scheme;
  std::string tracking_system;  // BIDS tracksys label: letters and digits only
  std::string manufacturer;
  std::string model;
  std::string serial;
  double nominal_rate_hz = 0.0;  // 0: irregular or unknown
  bool live = false;             // paced by the world, not by the rig clock
};

// Where a recording goes, for devices that write derivatives (the simulator's ground truth).
struct SessionOutput {
  std::filesystem::path dataset;
  std::string subject;
  std::string session;
};

struct SourceContext {
  Clock* clock = nullptr;
  TargetFeed* targets = nullptr;  // what the presenter has shown; null when there is no display
  std::optional<SessionOutput> output;
  std::array<double, 3> rest_position_m{};  // where a simulated hand starts (screen centre)
  std::uint64_t seed = 1;                   // the run's --seed, unless the URI gives one
};

class Source {
 public:
  virtual ~Source() = default;
  virtual const SourceInfo& info() const = 0;
  virtual void start() = 0;  // throws with a clear message if the device cannot start
  virtual ReadStatus read(Sample& out, TimeNs timeout_ns) = 0;
  virtual void stop() = 0;  // idempotent; also called by the destructor of every driver
  virtual std::string error() const { return {}; }  // why the last read returned Error
};

}  // namespace chaserig::acquisition
