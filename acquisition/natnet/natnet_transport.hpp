// Where NatNet datagrams come from: a UDP transport (multicast or Motive-style unicast) that
// stamps each datagram on its own receive thread, or a pcap file of a recorded session.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition::natnet {

// One received datagram, stamped with its arrival on the rig clock relative to the source's
// start, and where it came from (IPv4, host byte order).
struct Datagram {
  std::vector<std::uint8_t> bytes;
  TimeNs arrival_ns = 0;
  std::uint32_t from_ip = 0, to_ip = 0;
  std::uint16_t from_port = 0, to_port = 0;
};

class DatagramFeed {
 public:
  virtual ~DatagramFeed() = default;
  // The next datagram, waiting up to timeout_ns; false on timeout or at the end of a file.
  virtual bool next(Datagram& out, TimeNs timeout_ns) = 0;
  virtual bool ended() const = 0;  // a file's end: no datagram will come again
};

struct UdpOptions {
  bool multicast = false;
  std::string server = "127.0.0.1", local = "0.0.0.0", group = "239.255.42.99";
  std::uint16_t command_port = 1510, data_port = 1511;
};

// The client's sockets. Unicast, as Motive does it: one socket sends NAT_CONNECT to the server's
// command port and receives both the answers and the frames (which come from the data port), so
// it is never connect()ed. Multicast: a command socket for requests and a data socket joined to
// the group on the local interface. The receive thread keeps the connection alive (NAT_KEEPALIVE
// every 0.5 s) and sends echo requests for the clock mapping, their token the send time.
class UdpTransport final : public DatagramFeed {
 public:
  UdpTransport(UdpOptions options, Clock& clock, TimeNs t0);
  ~UdpTransport() override;
  void open();  // sockets and the receive thread; DeviceError naming address and port
  void close();
  void send_command(const std::vector<std::uint8_t>& message);
  bool next(Datagram& out, TimeNs timeout_ns) override;
  bool ended() const override { return false; }
  std::uint64_t overflow() const { return overflow_; }
  std::string describe() const;  // "unicast to 10.0.0.2:1510"

 private:
  void run();
  void receive_from(int fd);

  UdpOptions opt_;
  Clock& clock_;
  TimeNs t0_;
  std::uint32_t server_ip_ = 0;
  int command_fd_ = -1, data_fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Datagram> queue_;
  std::atomic<std::uint64_t> overflow_{0};
  static constexpr std::size_t kCapacity = 8192;
};

// A pcap file of received datagrams (raw IPv4 + UDP, nanosecond stamps relative to the start).
class PcapWriter {
 public:
  explicit PcapWriter(const std::filesystem::path& path);  // OutputError when it cannot
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;
  void write(const Datagram& d);
  void flush();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  void* pcap_ = nullptr;
  void* dumper_ = nullptr;
  std::vector<std::uint8_t> packet_;
};

class PcapFeed final : public DatagramFeed {
 public:
  explicit PcapFeed(const std::filesystem::path& path);  // InputError for a malformed file
  ~PcapFeed() override;
  PcapFeed(const PcapFeed&) = delete;
  PcapFeed& operator=(const PcapFeed&) = delete;
  bool next(Datagram& out, TimeNs timeout_ns) override;
  bool ended() const override { return ended_; }
  std::uint64_t not_udp() const { return not_udp_; }

 private:
  void* pcap_ = nullptr;
  int link_ = 0;
  bool ended_ = false;
  std::uint64_t not_udp_ = 0;
  std::filesystem::path path_;
};

// True for a file that starts with a pcap magic number (either byte order, micro or nano).
bool is_pcap_file(const std::filesystem::path& path);

}  // namespace chaserig::acquisition::natnet
