// POSIX UDP sockets for NatNet (a receive thread that stamps arrivals, keep-alives and echo
// requests) and the pcap capture of what arrived, written and read with libpcap.
#include "acquisition/natnet/natnet_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pcap/pcap.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "acquisition/natnet/natnet_packet.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::natnet {
namespace {

constexpr TimeNs kKeepAliveEvery = 500'000'000;  // NatNet wants one at least every second
constexpr TimeNs kEchoEvery = 50'000'000;
constexpr TimeNs kFirstEchoesEvery = 2'000'000;  // a quick first sync before the session runs
constexpr int kFirstEchoes = 8;

std::uint32_t parse_ip(const std::string& text, const char* what) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) {
    throw InputError(std::string("natnet: ") + what + " '" + text + "' is not an IPv4 address");
  }
  return ntohl(a.s_addr);
}

sockaddr_in address(std::uint32_t ip, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(ip);
  a.sin_port = htons(port);
  return a;
}

std::string ip_text(std::uint32_t ip) {
  in_addr a{};
  a.s_addr = htonl(ip);
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a, buf, sizeof buf);
  return buf;
}

[[noreturn]] void socket_failure(const std::string& what) {
  throw DeviceError("natnet: " + what + ": " + std::strerror(errno));
}

int udp_socket() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, IPPROTO_UDP);
  if (fd < 0) socket_failure("cannot create a UDP socket");
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const int buffer = 4 << 20;  // a burst of frames while the reader is busy
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  return fd;
}

void bind_to(int fd, std::uint32_t ip, std::uint16_t port, const std::string& what) {
  const sockaddr_in a = address(ip, port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    socket_failure("cannot bind " + what + " to " + ip_text(ip) + ":" + std::to_string(port));
  }
}

}  // namespace

UdpTransport::UdpTransport(UdpOptions options, Clock& clock, TimeNs t0)
    : opt_(std::move(options)), clock_(clock), t0_(t0) {
  server_ip_ = parse_ip(opt_.server, "server");
}

UdpTransport::~UdpTransport() { close(); }

std::string UdpTransport::describe() const {
  return std::string(opt_.multicast ? "multicast " + opt_.group + ":" +
                                          std::to_string(opt_.data_port) + ", commands to "
                                    : "unicast to ") +
         opt_.server + ":" + std::to_string(opt_.command_port);
}

void UdpTransport::open() {
  const std::uint32_t local = parse_ip(opt_.local, "local");
  command_fd_ = udp_socket();
  bind_to(command_fd_, local, 0, "the command socket");
  if (opt_.multicast) {
    const std::uint32_t group = parse_ip(opt_.group, "group");
    data_fd_ = udp_socket();
    bind_to(data_fd_, INADDR_ANY, opt_.data_port, "the data socket");
    ip_mreq m{};
    m.imr_multiaddr.s_addr = htonl(group);
    m.imr_interface.s_addr = htonl(local);
    if (::setsockopt(data_fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
      socket_failure("cannot join multicast group " + opt_.group + " on " + opt_.local);
    }
  }
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void UdpTransport::close() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  for (int* fd : {&command_fd_, &data_fd_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
}

void UdpTransport::send_command(const std::vector<std::uint8_t>& message) {
  const sockaddr_in to = address(server_ip_, opt_.command_port);
  // A lost request is sent again by its caller; a failed send shows as no answer.
  (void)::sendto(command_fd_, message.data(), message.size(), 0,
                 reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

void UdpTransport::receive_from(int fd) {
  std::array<std::uint8_t, 65536> buf;
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  const ssize_t n = ::recvfrom(fd, buf.data(), buf.size(), MSG_DONTWAIT,
                               reinterpret_cast<sockaddr*>(&from), &from_len);
  const TimeNs arrival = clock_.now() - t0_;  // first, before anything else can delay it
  if (n < 0) return;
  if (ntohl(from.sin_addr.s_addr) != server_ip_) return;  // only the server speaks to us
  Datagram d;
  d.arrival_ns = arrival;
  d.bytes.assign(buf.data(), buf.data() + n);
  d.from_ip = server_ip_;
  d.from_port = ntohs(from.sin_port);
  sockaddr_in self{};
  socklen_t self_len = sizeof self;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&self), &self_len);
  d.to_ip = ntohl(self.sin_addr.s_addr);
  d.to_port = ntohs(self.sin_port);
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= kCapacity) {
      ++overflow_;
      return;
    }
    queue_.push_back(std::move(d));
  }
  arrived_.notify_one();
}

void UdpTransport::run() {
  TimeNs next_keepalive = 0, next_echo = 0;
  int echoes = 0;
  std::array<pollfd, 2> fds{pollfd{command_fd_, POLLIN, 0}, pollfd{data_fd_, POLLIN, 0}};
  const nfds_t nfds = data_fd_ >= 0 ? 2 : 1;
  while (!stop_) {
    const TimeNs now = clock_.now() - t0_;
    if (now >= next_keepalive) {
      send_command(encode_request(kKeepAlive));
      next_keepalive = now + kKeepAliveEvery;
    }
    if (now >= next_echo) {
      send_command(encode_echo_request(static_cast<std::uint64_t>(clock_.now() - t0_)));
      next_echo = now + (++echoes < kFirstEchoes ? kFirstEchoesEvery : kEchoEvery);
    }
    const TimeNs wake = std::min(next_keepalive, next_echo) - (clock_.now() - t0_);
    const int wait_ms = static_cast<int>(std::clamp<TimeNs>(wake / 1'000'000, 0, 20));
    if (::poll(fds.data(), nfds, wait_ms) <= 0) continue;
    for (nfds_t i = 0; i < nfds; ++i) {
      if (fds[i].revents & POLLIN) receive_from(fds[i].fd);
    }
  }
}

bool UdpTransport::next(Datagram& out, TimeNs timeout_ns) {
  std::unique_lock lock(mutex_);
  if (!arrived_.wait_for(lock, std::chrono::nanoseconds(timeout_ns),
                         [&] { return !queue_.empty(); })) {
    return false;
  }
  out = std::move(queue_.front());
  queue_.pop_front();
  return true;
}

PcapWriter::PcapWriter(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  // "x": never over an existing capture (a session's raw data is not replaced).
  std::FILE* file = std::fopen(path.c_str(), "wbx");
  if (!file) {
    throw OutputError("natnet: cannot create the raw capture " + path.string() + ": " +
                      std::strerror(errno));
  }
  pcap_ = pcap_open_dead_with_tstamp_precision(DLT_RAW, 65535, PCAP_TSTAMP_PRECISION_NANO);
  if (pcap_) dumper_ = pcap_dump_fopen(static_cast<pcap_t*>(pcap_), file);
  if (!dumper_) {
    const std::string why = pcap_ ? pcap_geterr(static_cast<pcap_t*>(pcap_)) : "pcap_open_dead";
    std::fclose(file);
    if (pcap_) pcap_close(static_cast<pcap_t*>(pcap_));
    throw OutputError("natnet: cannot write the raw capture " + path.string() + ": " + why);
  }
}

PcapWriter::~PcapWriter() {
  pcap_dump_close(static_cast<pcap_dumper_t*>(dumper_));
  pcap_close(static_cast<pcap_t*>(pcap_));
}

void PcapWriter::write(const Datagram& d) {
  // IPv4 and UDP headers around the payload, so Wireshark dissects it as the NatNet it was.
  const std::size_t total = 20 + 8 + d.bytes.size();
  packet_.assign(total, 0);
  auto put16 = [&](std::size_t at, std::uint16_t v) {
    packet_[at] = static_cast<std::uint8_t>(v >> 8);
    packet_[at + 1] = static_cast<std::uint8_t>(v);
  };
  auto put32 = [&](std::size_t at, std::uint32_t v) {
    put16(at, static_cast<std::uint16_t>(v >> 16));
    put16(at + 2, static_cast<std::uint16_t>(v));
  };
  packet_[0] = 0x45;
  put16(2, static_cast<std::uint16_t>(std::min<std::size_t>(total, 65535)));
  packet_[8] = 64;  // TTL
  packet_[9] = IPPROTO_UDP;
  put32(12, d.from_ip);
  put32(16, d.to_ip);
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < 20; i += 2) sum += (packet_[i] << 8) | packet_[i + 1];
  while (sum >> 16) sum = (sum & 0xffff) + (sum >> 16);
  put16(10, static_cast<std::uint16_t>(~sum));
  put16(20, d.from_port);
  put16(22, d.to_port);
  put16(24, static_cast<std::uint16_t>(std::min<std::size_t>(8 + d.bytes.size(), 65535)));
  std::copy(d.bytes.begin(), d.bytes.end(), packet_.begin() + 28);
  pcap_pkthdr h{};
  h.ts.tv_sec = d.arrival_ns / kNsPerSecond;
  h.ts.tv_usec = d.arrival_ns % kNsPerSecond;  // nanoseconds: the file is nanosecond-stamped
  h.caplen = h.len = static_cast<bpf_u_int32>(total);
  pcap_dump(reinterpret_cast<u_char*>(dumper_), &h, packet_.data());
}

void PcapWriter::flush() { pcap_dump_flush(static_cast<pcap_dumper_t*>(dumper_)); }

PcapFeed::PcapFeed(const std::filesystem::path& path) : path_(path) {
  char err[PCAP_ERRBUF_SIZE] = {};
  pcap_ = pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, err);
  if (!pcap_) throw InputError("replay: " + path.string() + " is not a readable pcap: " + err);
  link_ = pcap_datalink(static_cast<pcap_t*>(pcap_));
  if (link_ != DLT_RAW && link_ != DLT_EN10MB) {
    pcap_close(static_cast<pcap_t*>(pcap_));
    throw InputError("replay: " + path.string() + ": link type " + std::to_string(link_) +
                     " is neither raw IPv4 nor Ethernet");
  }
}

PcapFeed::~PcapFeed() { pcap_close(static_cast<pcap_t*>(pcap_)); }

bool PcapFeed::next(Datagram& out, TimeNs) {
  while (!ended_) {
    pcap_pkthdr* h = nullptr;
    const u_char* p = nullptr;
    const int rc = pcap_next_ex(static_cast<pcap_t*>(pcap_), &h, &p);
    if (rc != 1) {
      ended_ = true;  // the end, or a torn last record of a killed run
      return false;
    }
    std::size_t at = link_ == DLT_EN10MB ? 14 : 0;
    const std::size_t n = h->caplen;
    auto get16 = [&](std::size_t i) { return static_cast<std::uint16_t>((p[i] << 8) | p[i + 1]); };
    if (n < at + 20 || (p[at] >> 4) != 4 || p[at + 9] != IPPROTO_UDP) {
      ++not_udp_;
      continue;
    }
    const std::size_t ihl = static_cast<std::size_t>(p[at] & 0x0f) * 4;
    if (ihl < 20 || n < at + ihl + 8) {
      ++not_udp_;
      continue;
    }
    out.from_ip = (static_cast<std::uint32_t>(get16(at + 12)) << 16) | get16(at + 14);
    out.to_ip = (static_cast<std::uint32_t>(get16(at + 16)) << 16) | get16(at + 18);
    at += ihl;
    out.from_port = get16(at);
    out.to_port = get16(at + 2);
    at += 8;
    out.bytes.assign(p + at, p + n);
    out.arrival_ns = static_cast<TimeNs>(h->ts.tv_sec) * kNsPerSecond + h->ts.tv_usec;
    return true;
  }
  return false;
}

bool is_pcap_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint32_t magic = 0;
  if (!in.read(reinterpret_cast<char*>(&magic), 4)) return false;
  return magic == 0xa1b2c3d4 || magic == 0xd4c3b2a1 || magic == 0xa1b23c4d || magic == 0x4d3cb2a1;
}

}  // namespace chaserig::acquisition::natnet
