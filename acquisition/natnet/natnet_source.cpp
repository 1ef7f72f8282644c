// The NatNet source: datagrams from the UDP transport (live) or a pcap (replay) go through one
// parser and one state machine (server info, model definitions, echo round trips, frames), so a
// replay of a session's raw capture gives the samples the live run gave.
#include "acquisition/natnet/natnet_source.hpp"

#include <charconv>
#include <iostream>
#include <map>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/recorded_stimulus.hpp"
#include "acquisition/interrupt.hpp"
#include "acquisition/natnet/natnet_clock.hpp"
#include "acquisition/natnet/natnet_packet.hpp"
#include "acquisition/natnet/natnet_transport.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition {
namespace {

using namespace natnet;

constexpr std::size_t kEchoesBeforeStart = 8;  // a first offset before any frame is mapped
constexpr TimeNs kResendEvery = 500'000'000;   // requests lost on the way are sent again
constexpr TimeNs kFlushEvery = 200'000'000;    // the raw capture reaches the disk this often
constexpr int kWarnings = 5;                   // bad packets warned about, then only counted

struct NatNetOptions {
  UdpOptions udp;
  std::string body;           // a rigid body's name or id; empty when tracking a marker
  std::optional<int> marker;  // a labelled marker's id
  TimeNs timeout_ns = 2'000'000'000;
};

class NatNetSource final : public Source {
 public:
  NatNetSource(std::string uri, const SourceContext& ctx, NatNetOptions o,
               std::optional<std::filesystem::path> replay_file)
      : ctx_(ctx), opt_(std::move(o)), replay_file_(std::move(replay_file)) {
    info_.uri = std::move(uri);
    info_.scheme = "natnet";
    info_.tracking_system = "natnet";
    info_.manufacturer = "OptiTrack";
    info_.model = "Motive (NatNet)";
    info_.live = !replay_file_;
    info_.position_frame = PositionFrame::Capture;  // Motive's metres, y up
    info_.channels.device_time = true;
    info_.channels.arrival_time = true;
    info_.channels.orientation = !opt_.marker;
    info_.channels.quality = true;
    info_.channels.quality_units = "m";
    info_.channels.quality_description =
        opt_.marker ? "labelled marker residual" : "rigid body mean marker error";
    if (replay_file_) {
      if (const auto session = session_of_raw_capture(*replay_file_)) {
        stimulus_ = recorded_stimulus_of(*session);
      }
    }
  }
  ~NatNetSource() override { stop(); }

  const SourceInfo& info() const override { return info_; }
  const RecordedStimulus* recorded_stimulus() const override {
    return stimulus_ ? &*stimulus_ : nullptr;
  }
  std::string error() const override { return error_; }

  void start(TimeNs origin_ns) override {
    // The session start is the time base; a reconnect keeps it, so stamps stay comparable.
    if (!started_once_) {
      t0_ = origin_ns;
      started_once_ = true;
      if (!replay_file_ && ctx_.output && ctx_.output->keep_raw) {
        raw_ = std::make_unique<PcapWriter>(ctx_.output->paths("natnet").raw_capture("pcap"));
      }
    }
    try {
      if (replay_file_) {
        feed_ = std::make_unique<PcapFeed>(*replay_file_);
      } else {
        auto udp = std::make_unique<UdpTransport>(opt_.udp, *ctx_.clock, t0_);
        udp->open();
        transport_ = udp.get();
        feed_ = std::move(udp);
      }
      handshake();
    } catch (...) {
      if (raw_ && frames_ == 0) {  // a server that never streamed: its capture holds nothing
        const auto path = raw_->path();
        raw_.reset();
        std::error_code ec;
        std::filesystem::remove(path, ec);
      }
      throw;
    }
    last_frame_at_ = ctx_.clock->now();
  }

  ReadStatus read(Sample& out, TimeNs timeout_ns) override {
    if (!feed_) return ReadStatus::Error;
    const TimeNs deadline = ctx_.clock->now() + timeout_ns;
    Datagram d;
    for (;;) {
      const TimeNs now = ctx_.clock->now();
      const TimeNs wait = replay_file_ ? 0 : std::max<TimeNs>(0, deadline - now);
      if (!feed_->next(d, wait)) {
        if (feed_->ended()) return ReadStatus::EndOfStream;
        if (ctx_.clock->now() - last_frame_at_ > opt_.timeout_ns) {
          error_ = "natnet: no frames from " + opt_.udp.server + ":" +
                   std::to_string(opt_.udp.command_port) + " for " +
                   std::to_string(seconds_from_ns(opt_.timeout_ns)) + " s";
          return ReadStatus::Error;
        }
        return ReadStatus::Timeout;
      }
      if (handle(d, &out)) {
        last_frame_at_ = ctx_.clock->now();
        return ReadStatus::Ok;
      }
      if (!replay_file_ && ctx_.clock->now() >= deadline) return ReadStatus::Timeout;
    }
  }

  void stop() override {
    if (transport_) {
      transport_overflow_ += transport_->overflow();
      transport_->close();
    }
    transport_ = nullptr;
    feed_.reset();
    if (raw_) raw_->flush();
  }

  nlohmann::json session_facts() const override {
    nlohmann::json reasons = nlohmann::json::object();
    for (const auto& [why, n] : skipped_by_reason_) reasons[why] = n;
    nlohmann::json j = {
        {"URI", info_.uri},
        {"Protocol", "NatNet"},
        {"NatNetVersion", server_.natnet_version.text()},
        {"ServerApplication", server_.app_name + " " + server_.app_version.text()},
        {"ServerClock_Hz", server_.clock_frequency_hz},
        {"Transport",
         replay_file_ ? "replay of " + replay_file_->string()
                      : (opt_.udp.multicast ? std::string("multicast") : std::string("unicast"))},
        {"Server", opt_.udp.server + ":" + std::to_string(opt_.udp.command_port)},
        {"Tracked", opt_.marker ? "labelled marker" : "rigid body " + opt_.body},
        {"Frames", frames_},
        {"DroppedFrames", dropped_frames_},
        {"SkippedPackets", skipped_},
        {"SkippedPacketReasons", reasons},
        {"TransportOverflow", transport_overflow_ + (transport_ ? transport_->overflow() : 0)},
        {"ClockMapping", clock_.to_json()},
    };
    if (opt_.marker) {
      j["MarkerId"] = *opt_.marker;
    } else {
      j["RigidBodyId"] = body_id_;
    }
    return j;
  }

 private:
  bool ready() const {
    return have_info_ && have_models_ && clock_.round_trips() >= kEchoesBeforeStart;
  }

  // Server info, model definitions and a first clock sync, before the first frame is delivered.
  void handshake() {
    const TimeNs give_up = ctx_.clock->now() + opt_.timeout_ns;
    TimeNs next_request = ctx_.clock->now();
    Datagram d;
    while (!ready()) {
      if (transport_ && ctx_.clock->now() >= next_request) {
        if (!have_info_) transport_->send_command(encode_connect({4, 1, 0, 0}));
        if (!have_models_) transport_->send_command(encode_request(kRequestModelDef));
        next_request = ctx_.clock->now() + kResendEvery;
      }
      if (feed_->next(d, 10'000'000)) {
        handle(d, nullptr);
        continue;
      }
      if (feed_->ended()) {
        throw InputError("replay: " + replay_file_->string() + " ends before " + missing() +
                         " (not a NatNet capture of ChaseRig's?)");
      }
      if (interrupt_requested() || ctx_.clock->now() >= give_up) {
        throw DeviceError("natnet: no " + missing() + " from " + transport_->describe() +
                          " within " + std::to_string(seconds_from_ns(opt_.timeout_ns)) +
                          " s (is Motive streaming there, and the mode right?)");
      }
    }
    if (!server_.natnet_version.at_least(3, 0)) {
      throw DeviceError("natnet: the server streams NatNet " + server_.natnet_version.text() +
                        "; ChaseRig reads 3.0 and later");
    }
    resolve_body();
  }

  std::string missing() const {
    if (!have_info_) return "server info (NAT_SERVERINFO)";
    if (!have_models_) return "model definitions (NAT_MODELDEF)";
    return "echo answers for the clock mapping (NAT_ECHORESPONSE)";
  }

  void resolve_body() {
    if (opt_.marker) return;
    if (opt_.body.empty() && models_.rigid_bodies.size() == 1) {  // a standalone capture's one
      opt_.body = models_.rigid_bodies.front().name;
    }
    int id = 0;
    const auto* b = opt_.body.data();
    const auto [end, ec] = std::from_chars(b, b + opt_.body.size(), id);
    if (ec == std::errc{} && end == b + opt_.body.size()) {
      body_id_ = id;
      return;
    }
    std::string names;
    for (const auto& rb : models_.rigid_bodies) {
      if (rb.name == opt_.body) {
        body_id_ = rb.id;
        return;
      }
      names += (names.empty() ? "" : ", ") + rb.name + " (id " + std::to_string(rb.id) + ")";
    }
    throw DeviceError("natnet: no rigid body named '" + opt_.body + "' on " + opt_.udp.server +
                      "; it streams " + (names.empty() ? std::string("none") : names));
  }

  void skip(const Datagram& d, const char* why) {
    ++skipped_;
    ++skipped_by_reason_[why];
    if (skipped_ <= kWarnings) {
      std::cerr << "chaserig: warning: natnet: skipped a packet (" << why << ") of "
                << d.bytes.size() << " bytes at " << seconds_from_ns(d.arrival_ns) << " s"
                << (skipped_ == kWarnings ? " (further ones only counted)" : "") << "\n";
    }
  }

  // One datagram through the parser; true when it gave a sample into `out`.
  bool handle(const Datagram& d, Sample* out) {
    if (replay_file_) ctx_.clock->sleep_until(t0_ + d.arrival_ns);  // the run's clock follows
    if (raw_) {
      raw_->write(d);
      if (d.arrival_ns >= next_flush_) {
        raw_->flush();
        next_flush_ = d.arrival_ns + kFlushEvery;
      }
    }
    Header h;
    std::span<const std::uint8_t> payload;
    if (const auto s = parse_header(d.bytes, h, payload); s != ParseStatus::Ok) {
      skip(d, to_string(s));
      return false;
    }
    ParseStatus s = ParseStatus::Ok;
    switch (h.id) {
      case kServerInfo:
        s = parse_server_info(payload, server_);
        have_info_ = s == ParseStatus::Ok;
        break;
      case kModelDef:
        if (!have_info_) break;  // its layout depends on the version server info states
        s = parse_model_definitions(payload, server_.natnet_version, models_);
        have_models_ = have_models_ || s == ParseStatus::Ok;
        break;
      case kEchoResponse: {
        EchoResponse e;
        s = parse_echo_response(payload, e);
        if (s == ParseStatus::Ok && have_info_) {
          clock_.add_round_trip(static_cast<TimeNs>(e.token), d.arrival_ns,
                                ticks_to_ns(e.server_ticks, server_.clock_frequency_hz));
        }
        break;
      }
      case kFrameOfData:
        if (!ready() || !out) break;  // before the handshake: no version or clock yet
        s = parse_frame(payload, server_.natnet_version, frame_);
        if (s == ParseStatus::Ok) return to_sample(d, *out);
        break;
      default:
        break;  // keep-alive answers, message strings, unrecognised-request replies
    }
    if (s != ParseStatus::Ok) skip(d, to_string(s));
    return false;
  }

  bool to_sample(const Datagram& d, Sample& out) {
    const auto number = static_cast<std::uint32_t>(frame_.frame_number);
    if (last_frame_ && number <= *last_frame_) {
      skip(d, "repeated or reordered frame");
      return false;
    }
    if (last_frame_) dropped_frames_ += number - *last_frame_ - 1;
    last_frame_ = number;
    ++frames_;
    out = Sample{};
    out.sequence = number;
    const TimeNs device_ns =
        server_.clock_frequency_hz > 0
            ? ticks_to_ns(frame_.mid_exposure_ticks, server_.clock_frequency_hz)
            : ns_from_seconds(frame_.timestamp_s);
    out.device_time_ns = device_ns;
    TimeNs host =
        server_.clock_frequency_hz > 0 && clock_.synced() ? clock_.to_rig(device_ns) : d.arrival_ns;
    // A refined mapping must not move a frame before the previous one (the guard refuses it).
    if (last_host_ && host <= *last_host_) host = *last_host_ + 1;
    last_host_ = host;
    out.host_time_ns = t0_ + host;
    out.arrival_time_ns = t0_ + d.arrival_ns;
    if (opt_.marker) {
      for (const auto& m : frame_.labeled_markers) {
        if (m.id != *opt_.marker) continue;
        out.valid = !m.occluded();
        out.position_m = {m.position_m[0], m.position_m[1], m.position_m[2]};
        out.quality = static_cast<double>(m.residual_m);
      }
    } else {
      for (const auto& b : frame_.rigid_bodies) {
        if (b.id != body_id_ || !b.tracking_valid()) continue;
        out.valid = true;
        out.position_m = {b.position_m[0], b.position_m[1], b.position_m[2]};
        const auto& q = b.orientation_xyzw;
        out.orientation = {q[3], q[0], q[1], q[2]};
        out.quality = static_cast<double>(b.mean_error_m);
      }
    }
    if (!out.valid) {  // not tracked: n/a, never the last pose
      out.position_m = {0, 0, 0};
      out.orientation.reset();
      out.quality.reset();
    }
    return true;
  }

  SourceContext ctx_;
  NatNetOptions opt_;
  std::optional<std::filesystem::path> replay_file_;
  SourceInfo info_;
  std::optional<RecordedStimulus> stimulus_;
  std::unique_ptr<DatagramFeed> feed_;
  UdpTransport* transport_ = nullptr;  // feed_ when live
  std::unique_ptr<PcapWriter> raw_;
  TimeNs t0_ = 0, next_flush_ = 0, last_frame_at_ = 0;
  bool started_once_ = false, have_info_ = false, have_models_ = false;
  ServerInfo server_;
  ModelDefinitions models_;
  ClockMapping clock_;
  Frame frame_;
  int body_id_ = -1;
  std::optional<std::uint32_t> last_frame_;
  std::optional<TimeNs> last_host_;
  std::uint64_t frames_ = 0, dropped_frames_ = 0, skipped_ = 0, transport_overflow_ = 0;
  std::map<std::string, std::uint64_t> skipped_by_reason_;
  std::string error_;
};

std::vector<DeviceOption> natnet_options() {
  std::vector<DeviceOption> o = {
      text_option("server", "127.0.0.1", "IPv4 address of the Motive (NatNet) server"),
      text_option("local", "0.0.0.0", "IPv4 address of this machine's interface to the server"),
      choice_option("mode", {"unicast", "multicast"}, "how Motive streams (its Transmission Type)"),
      integer_option("command_port", 1510, 1, 65535, "the server's command port"),
      integer_option("data_port", 1511, 1, 65535, "the data port (multicast)"),
      text_option("group", "239.255.42.99", "multicast group Motive streams to"),
      text_option("body", std::nullopt, "rigid body to track, by name or streaming id"),
      integer_option("marker", std::nullopt, INT32_MIN, INT32_MAX,
                     "labelled marker id to track instead of a rigid body"),
      number_option("timeout", 2, 0.1, 60, "s", "how long to wait for the server or a frame"),
  };
  o[6].default_note = "required unless marker is given";
  o[7].default_note = "none";
  return o;
}

NatNetOptions options_from(const DeviceOptions& opt, const std::string& uri) {
  NatNetOptions o;
  o.udp.server = opt.text("server");
  o.udp.local = opt.text("local");
  o.udp.multicast = opt.text("mode") == "multicast";
  o.udp.command_port = static_cast<std::uint16_t>(opt.integer("command_port"));
  o.udp.data_port = static_cast<std::uint16_t>(opt.integer("data_port"));
  o.udp.group = opt.text("group");
  o.body = opt.given_text("body").value_or("");
  if (const auto m = opt.given_integer("marker")) o.marker = static_cast<int>(*m);
  o.timeout_ns = ns_from_seconds(opt.number("timeout"));
  if (o.body.empty() == !o.marker) {
    throw InputError("device '" + uri + "': natnet needs exactly one of body=NAME|ID or marker=ID");
  }
  return o;
}

}  // namespace

DeviceScheme natnet_scheme() {
  DeviceScheme s;
  s.scheme = "natnet";
  s.summary = "OptiTrack Motive over NatNet 3.0-4.1: a rigid body or labelled marker";
  s.example = "natnet:?server=192.168.1.10&local=192.168.1.20&mode=unicast&body=finger";
  s.options = natnet_options();
  s.open = [](const DeviceUri& uri, const DeviceOptions& opt,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("natnet: needs a rig clock");
    return std::make_unique<NatNetSource>(uri.text(), ctx, options_from(opt, uri.text()),
                                          std::nullopt);
  };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions&) { return true; };
  s.reads_raw = [](const std::filesystem::path& p) { return natnet::is_pcap_file(p); };
  s.open_raw = [](const std::filesystem::path& path, const DeviceOptions&,
                  const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    // What was tracked is in the capture's session (ChaseRig.Device); a standalone capture
    // tracks its only rigid body.
    NatNetOptions o;
    if (const auto session = session_of_raw_capture(path)) {
      const auto events = session->events_json();
      if (std::filesystem::exists(events)) {
        const auto rig = read_json_file(events).value("ChaseRig", nlohmann::json::object());
        const auto device = rig.value("Device", nlohmann::json::object());
        if (device.is_object() && device.contains("MarkerId")) {
          o.marker = device["MarkerId"].get<int>();
        } else if (device.is_object() && device.contains("RigidBodyId")) {
          o.body = std::to_string(device["RigidBodyId"].get<int>());
        }
      }
    }
    return std::make_unique<NatNetSource>("replay:" + path.string(), ctx, o, path);
  };
  return s;
}

}  // namespace chaserig::acquisition
