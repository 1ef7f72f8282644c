// The loopback NatNet server: a command thread answering connect, model-definition, keep-alive
// and echo requests, and frames sent on demand from its data port, as Motive sends them.
#include "tests/acquisition/natnet_emulator.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace chaserig::testing_support {
namespace {

class Writer {
 public:
  template <typename T>
  void put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void vec3(const nn::Vec3f& v) {
    for (float x : v) put(x);
  }
  void string(const std::string& s) {
    bytes.insert(bytes.end(), s.begin(), s.end());
    bytes.push_back(0);
  }
  // A 4.1 size field: reserved now, filled when the section ends.
  std::size_t begin_size(bool sized) {
    if (!sized) return SIZE_MAX;
    put<std::int32_t>(0);
    return bytes.size();
  }
  void end_size(std::size_t at) {
    if (at == SIZE_MAX) return;
    const auto n = static_cast<std::int32_t>(bytes.size() - at);
    std::memcpy(bytes.data() + at - 4, &n, 4);
  }
  std::vector<std::uint8_t> message(std::uint16_t id) const {
    // Sized once (GCC 12 at -O3 sees a false out-of-bounds copy in insert after a 4-byte vector).
    std::vector<std::uint8_t> out(4 + bytes.size());
    const auto n = static_cast<std::uint16_t>(bytes.size());
    std::memcpy(out.data(), &id, 2);
    std::memcpy(out.data() + 2, &n, 2);
    if (!bytes.empty()) std::memcpy(out.data() + 4, bytes.data(), bytes.size());
    return out;
  }
  std::vector<std::uint8_t> bytes;
};

void body(Writer& w, const nn::RigidBody& b) {
  w.put(b.id);
  w.vec3(b.position_m);
  for (float q : b.orientation_xyzw) w.put(q);
  w.put(b.mean_error_m);
  w.put(b.params);
}

int udp_bound() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, IPPROTO_UDP);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    throw std::runtime_error("emulator: cannot bind a loopback socket");
  }
  return fd;
}

std::uint16_t port_of(int fd) {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  return ntohs(a.sin_port);
}

acquisition::TimeNs steady_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::vector<std::uint8_t> encode_frame(const FrameSpec& f, const nn::Version& v) {
  const bool sized = v.at_least(4, 1);
  Writer w;
  w.put(f.number);
  w.put<std::int32_t>(1);  // marker sets
  auto s = w.begin_size(sized);
  w.string("all");
  w.put(static_cast<std::int32_t>(f.marker_set.size()));
  for (const auto& p : f.marker_set) w.vec3(p);
  w.end_size(s);
  w.put<std::int32_t>(0);  // legacy other markers
  w.end_size(w.begin_size(sized));
  w.put(static_cast<std::int32_t>(f.bodies.size()));
  s = w.begin_size(sized);
  for (const auto& b : f.bodies) body(w, b);
  w.end_size(s);
  w.put<std::int32_t>(1);  // one skeleton of one bone
  s = w.begin_size(sized);
  w.put<std::int32_t>(7);
  w.put<std::int32_t>(1);
  body(w, nn::RigidBody{70001, {1, 2, 3}, {0, 0, 0, 1}, 0.001f, 1});
  w.end_size(s);
  if (sized) {  // one asset of one rigid body and no markers, skipped by its size
    w.put<std::int32_t>(1);
    s = w.begin_size(true);
    w.put<std::int32_t>(3);
    w.put<std::int32_t>(1);
    body(w, nn::RigidBody{});
    w.put<std::int32_t>(0);
    w.end_size(s);
  }
  w.put(static_cast<std::int32_t>(f.markers.size()));
  s = w.begin_size(sized);
  for (const auto& m : f.markers) {
    w.put(m.id);
    w.vec3(m.position_m);
    w.put(m.size_m);
    w.put(m.params);
    w.put(m.residual_m);
  }
  w.end_size(s);
  w.put<std::int32_t>(1);  // a force plate: 2 channels of 3 samples
  s = w.begin_size(sized);
  w.put<std::int32_t>(1);
  w.put<std::int32_t>(2);
  for (int c = 0; c < 2; ++c) {
    w.put<std::int32_t>(3);
    for (int k = 0; k < 3; ++k) w.put(0.5f * static_cast<float>(k));
  }
  w.end_size(s);
  w.put<std::int32_t>(0);  // devices
  w.end_size(w.begin_size(sized));
  w.put<std::uint32_t>(0x01020304);
  w.put<std::uint32_t>(0);
  w.put(f.timestamp_s);
  w.put(f.mid_exposure_ticks);
  w.put(f.received_ticks);
  w.put(f.transmit_ticks);
  if (sized) {
    w.put<std::uint32_t>(12);
    w.put<std::uint32_t>(34);
  }
  w.put<std::int16_t>(0);
  w.put<std::int32_t>(0);
  return w.message(nn::kFrameOfData);
}

std::vector<std::uint8_t> encode_model_definitions(const std::vector<nn::RigidBodyDescription>& b,
                                                   const nn::Version& v) {
  const bool sized = v.at_least(4, 1);
  Writer w;
  w.put(static_cast<std::int32_t>(b.size() + 2));
  w.put<std::int32_t>(0);  // a marker set
  auto s = w.begin_size(sized);
  w.string("all");
  w.put<std::int32_t>(2);
  w.string("m1");
  w.string("m2");
  w.end_size(s);
  for (const auto& d : b) {
    w.put<std::int32_t>(1);
    s = w.begin_size(sized);
    w.string(d.name);
    w.put(d.id);
    w.put(d.parent_id);
    w.vec3(d.offset_m);
    w.put<std::int32_t>(1);  // one marker: offset, active label, (4.0+) name
    w.vec3({0.01f, 0, 0});
    w.put<std::int32_t>(0);
    if (v.major >= 4) w.string("marker1");
    w.end_size(s);
  }
  w.put<std::int32_t>(5);  // a camera
  s = w.begin_size(sized);
  w.string("cam1");
  for (int k = 0; k < 7; ++k) w.put(0.0f);
  w.end_size(s);
  return w.message(nn::kModelDef);
}

std::vector<std::uint8_t> encode_server_info(const nn::Version& v, std::uint64_t clock_hz,
                                             std::uint16_t data_port) {
  Writer w;
  w.bytes.assign(256, 0);
  std::memcpy(w.bytes.data(), "Motive", 6);
  for (int x : {3, 1, 0, 0}) w.put(static_cast<std::uint8_t>(x));
  for (int x : {v.major, v.minor, v.build, v.revision}) w.put(static_cast<std::uint8_t>(x));
  w.put(clock_hz);
  w.put(data_port);
  w.put<std::uint8_t>(0);
  for (int x : {239, 255, 42, 99}) w.put(static_cast<std::uint8_t>(x));
  return w.message(nn::kServerInfo);
}

NatNetEmulator::NatNetEmulator(EmulatorOptions options) : options_(std::move(options)) {
  command_fd_ = udp_bound();
  data_fd_ = udp_bound();
  command_port_ = port_of(command_fd_);
  data_port_ = port_of(data_fd_);
  if (!options_.multicast_group.empty()) {
    const int probe = udp_bound();  // a port free now, for the client to bind
    multicast_port_ = port_of(probe);
    ::close(probe);
    const in_addr loopback{htonl(INADDR_LOOPBACK)};
    const unsigned char loop = 1;
    ::setsockopt(data_fd_, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
    ::setsockopt(data_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  }
  thread_ = std::thread([this] { run(); });
}

NatNetEmulator::~NatNetEmulator() {
  stop_ = true;
  thread_.join();
  ::close(command_fd_);
  ::close(data_fd_);
}

std::uint64_t NatNetEmulator::ticks_at(acquisition::TimeNs rig_ns) const {
  const long double server_s =
      (1.0L + options_.drift_ppm * 1e-6L) * (rig_ns * 1e-9L) + options_.offset_s;
  return static_cast<std::uint64_t>(std::llround(server_s * options_.clock_hz));
}

bool NatNetEmulator::wait_connected(acquisition::TimeNs timeout_ns) const {
  const auto until = steady_now() + timeout_ns;
  while (!connected_ && steady_now() < until) std::this_thread::yield();
  return connected_;
}

bool NatNetEmulator::wait_echoes(int n, acquisition::TimeNs timeout_ns) const {
  const auto until = steady_now() + timeout_ns;
  while (echoes_ < n && steady_now() < until) std::this_thread::yield();
  return echoes_ >= n;
}

void NatNetEmulator::send(const std::vector<std::uint8_t>& datagram) {
  sockaddr_in to{};
  {
    std::lock_guard lock(client_mutex_);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(client_ip_);
    to.sin_port = htons(client_port_);
  }
  if (!options_.multicast_group.empty()) {
    ::inet_pton(AF_INET, options_.multicast_group.c_str(), &to.sin_addr);
    to.sin_port = htons(multicast_port_);
  }
  ::sendto(data_fd_, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&to),
           sizeof to);
}

void NatNetEmulator::run() {
  pollfd p{command_fd_, POLLIN, 0};
  std::vector<std::uint8_t> buf(65536);
  while (!stop_) {
    if (::poll(&p, 1, 10) <= 0) continue;
    sockaddr_in from{};
    socklen_t n = sizeof from;
    const ssize_t len =
        ::recvfrom(command_fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &n);
    if (len < 4) continue;
    std::uint16_t id = 0;
    std::memcpy(&id, buf.data(), 2);
    std::vector<std::uint8_t> reply;
    if (id == nn::kConnect) {
      {
        std::lock_guard lock(client_mutex_);
        client_ip_ = ntohl(from.sin_addr.s_addr);
        client_port_ = ntohs(from.sin_port);
      }
      reply = encode_server_info(options_.version, options_.clock_hz, data_port_);
    } else if (id == nn::kRequestModelDef) {
      reply = encode_model_definitions(options_.bodies, options_.version);
      connected_ = true;
    } else if (id == nn::kKeepAlive) {
      ++keepalives_;
    } else if (id == nn::kEchoRequest && len >= 12) {
      Writer w;
      w.bytes.assign(buf.begin() + 4, buf.begin() + 12);
      w.put(ticks_at(steady_now()));
      reply = w.message(nn::kEchoResponse);
      ++echoes_;
    }
    if (!reply.empty()) {
      ::sendto(command_fd_, reply.data(), reply.size(), 0, reinterpret_cast<sockaddr*>(&from), n);
    }
  }
}

}  // namespace chaserig::testing_support
