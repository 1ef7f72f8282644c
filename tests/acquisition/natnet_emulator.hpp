// A NatNet server on loopback for tests and benchmarks: encodes server info, model definitions
// and frames of any version, answers echo requests on a clock with a known offset and drift.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "acquisition/clock.hpp"
#include "acquisition/natnet/natnet_packet.hpp"

namespace chaserig::testing_support {

namespace nn = acquisition::natnet;

struct FrameSpec {
  std::int32_t number = 0;
  std::vector<nn::RigidBody> bodies;
  std::vector<nn::LabeledMarker> markers;
  std::vector<nn::Vec3f> marker_set;  // one marker set, "all"
  std::uint64_t mid_exposure_ticks = 0, received_ticks = 0, transmit_ticks = 0;
  double timestamp_s = 0;
};

// The wire bytes, as a server of that version sends them (4.1 with its section sizes).
std::vector<std::uint8_t> encode_frame(const FrameSpec& f, const nn::Version& v);
std::vector<std::uint8_t> encode_model_definitions(const std::vector<nn::RigidBodyDescription>& b,
                                                   const nn::Version& v);
std::vector<std::uint8_t> encode_server_info(const nn::Version& v, std::uint64_t clock_hz,
                                             std::uint16_t data_port);

struct EmulatorOptions {
  nn::Version version{4, 1, 0, 0};
  std::vector<nn::RigidBodyDescription> bodies;
  std::uint64_t clock_hz = 10'000'000;
  double offset_s = 4321.125;  // server clock = (1 + drift) * rig clock + offset
  double drift_ppm = 50.0;
  // Multicast, as Motive's default: frames go to this group on loopback instead of the client.
  std::string multicast_group = {};
};

class NatNetEmulator {
 public:
  explicit NatNetEmulator(EmulatorOptions options);
  ~NatNetEmulator();
  std::uint16_t command_port() const { return command_port_; }
  // The port multicast frames are sent to (a free one, chosen at construction).
  std::uint16_t multicast_port() const { return multicast_port_; }
  // The server clock at a rig (steady clock) time, in ticks.
  std::uint64_t ticks_at(acquisition::TimeNs rig_ns) const;
  bool wait_connected(acquisition::TimeNs timeout_ns) const;
  // Waits (bounded) until this many echo requests have been answered.
  bool wait_echoes(int n, acquisition::TimeNs timeout_ns) const;
  // Sends from the data port to the connected client.
  void send(const std::vector<std::uint8_t>& datagram);
  void send_frame(const FrameSpec& f) { send(encode_frame(f, options_.version)); }
  int keepalives() const { return keepalives_; }
  const EmulatorOptions& options() const { return options_; }

 private:
  void run();
  EmulatorOptions options_;
  int command_fd_ = -1, data_fd_ = -1;
  std::uint16_t command_port_ = 0, data_port_ = 0, multicast_port_ = 0;
  std::atomic<bool> stop_{false}, connected_{false};
  std::atomic<int> keepalives_{0}, echoes_{0};
  std::mutex client_mutex_;
  std::uint32_t client_ip_ = 0;
  std::uint16_t client_port_ = 0;
  std::thread thread_;
};

}  // namespace chaserig::testing_support
