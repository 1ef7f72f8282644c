// The NatNet parser: a bounds-checked little-endian cursor and one function per message. Every
// read is checked, so a short, long or inconsistent datagram gives a status, never a crash.
#include "acquisition/natnet/natnet_packet.hpp"

#include <bit>
#include <cstring>

namespace chaserig::acquisition::natnet {
namespace {

static_assert(std::endian::native == std::endian::little, "NatNet is little-endian on the wire");

constexpr std::size_t kNameBytes = 256;  // sSender's fixed name field

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <typename T>
  T get() {
    T v{};
    if (status_ != ParseStatus::Ok) return v;
    if (remaining() < sizeof(T)) {
      fail(ParseStatus::Truncated);
      return v;
    }
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  Vec3f vec3() { return {get<float>(), get<float>(), get<float>()}; }
  void skip(std::size_t n) {
    if (status_ != ParseStatus::Ok) return;
    if (remaining() < n) return fail(ParseStatus::Truncated);
    pos_ += n;
  }
  // A NUL-terminated string; its terminator must lie inside the datagram.
  void string(std::string& out) {
    if (status_ != ParseStatus::Ok) return;
    const auto* start = bytes_.data() + pos_;
    const void* nul = std::memchr(start, 0, remaining());
    if (!nul) return fail(ParseStatus::Truncated);
    const auto len = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - start);
    out.assign(reinterpret_cast<const char*>(start), len);
    pos_ += len + 1;
  }
  void skip_string() {
    if (status_ != ParseStatus::Ok) return;
    const void* nul = std::memchr(bytes_.data() + pos_, 0, remaining());
    if (!nul) return fail(ParseStatus::Truncated);
    pos_ = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - bytes_.data()) + 1;
  }
  // A count of elements at least `min_bytes` each: one that cannot fit what is left is refused
  // before anything is allocated for it.
  std::size_t count(std::size_t min_bytes) {
    const auto n = get<std::int32_t>();
    if (status_ != ParseStatus::Ok) return 0;
    if (n < 0) {
      fail(ParseStatus::Malformed);
      return 0;
    }
    if (min_bytes > 0 && static_cast<std::size_t>(n) > remaining() / min_bytes) {
      fail(ParseStatus::Truncated);
      return 0;
    }
    return static_cast<std::size_t>(n);
  }
  void fail(ParseStatus s) {
    if (status_ == ParseStatus::Ok) status_ = s;
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  ParseStatus status() const { return status_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  ParseStatus status_ = ParseStatus::Ok;
};

// From 4.1 each frame section and each model description starts with its size in bytes; the
// parsed content must fill it exactly.
class SizedSection {
 public:
  SizedSection(Reader& r, bool sized) : r_(r), sized_(sized) {
    if (sized_) {
      declared_ = r_.count(0);
      start_ = r_.pos();
      if (r_.status() == ParseStatus::Ok && declared_ > r_.remaining()) {
        r_.fail(ParseStatus::Truncated);
      }
    }
  }
  void finish() {
    if (sized_ && r_.status() == ParseStatus::Ok && r_.pos() - start_ != declared_) {
      r_.fail(ParseStatus::Malformed);
    }
  }
  std::size_t declared() const { return declared_; }

 private:
  Reader& r_;
  bool sized_;
  std::size_t declared_ = 0, start_ = 0;
};

Version version_bytes(Reader& r) {
  Version v;
  v.major = r.get<std::uint8_t>();
  v.minor = r.get<std::uint8_t>();
  v.build = r.get<std::uint8_t>();
  v.revision = r.get<std::uint8_t>();
  return v;
}

RigidBody rigid_body(Reader& r) {
  RigidBody b;
  b.id = r.get<std::int32_t>();
  b.position_m = r.vec3();
  b.orientation_xyzw = {r.get<float>(), r.get<float>(), r.get<float>(), r.get<float>()};
  b.mean_error_m = r.get<float>();
  b.params = r.get<std::int16_t>();
  return b;
}
constexpr std::size_t kRigidBodyBytes = 4 + 12 + 16 + 4 + 2;

void skip_analog_channels(Reader& r, std::size_t items) {
  for (std::size_t i = 0; i < items && r.status() == ParseStatus::Ok; ++i) {
    r.skip(4);  // id
    const std::size_t channels = r.count(4);
    for (std::size_t c = 0; c < channels && r.status() == ParseStatus::Ok; ++c) {
      r.skip(4 * r.count(4));
    }
  }
}

void rigid_body_description(Reader& r, const Version& v, RigidBodyDescription& d) {
  r.string(d.name);
  d.id = r.get<std::int32_t>();
  d.parent_id = r.get<std::int32_t>();
  d.offset_m = r.vec3();
  const std::size_t markers = r.count(16);
  r.skip(markers * 16);  // marker offsets and active labels
  if (v.major >= 4) {
    for (std::size_t i = 0; i < markers; ++i) r.skip_string();
  }
}

void skip_description(Reader& r, const Version& v, std::int32_t type) {
  switch (type) {
    case 2: {  // skeleton: name, id, bones
      r.skip_string();
      r.skip(4);
      const std::size_t bones = r.count(20);
      RigidBodyDescription bone;
      for (std::size_t i = 0; i < bones && r.status() == ParseStatus::Ok; ++i) {
        rigid_body_description(r, v, bone);
      }
      break;
    }
    case 3: {  // force plate: id, serial, size, origin, calibration, corners, types, channels
      r.skip(4);
      r.skip_string();
      r.skip(8 + 12 + 12 * 12 * 4 + 12 * 4 + 8);
      const std::size_t channels = r.count(1);
      for (std::size_t i = 0; i < channels; ++i) r.skip_string();
      break;
    }
    case 4: {  // device: id, name, serial, types, channels
      r.skip(4);
      r.skip_string();
      r.skip_string();
      r.skip(8);
      const std::size_t channels = r.count(1);
      for (std::size_t i = 0; i < channels; ++i) r.skip_string();
      break;
    }
    case 5:  // camera: name, position, orientation
      r.skip_string();
      r.skip(12 + 16);
      break;
    default:
      // Before 4.1 a description of unknown kind has no size, so nothing after it can be read.
      r.fail(ParseStatus::Malformed);
  }
}

}  // namespace

const char* to_string(ParseStatus s) {
  switch (s) {
    case ParseStatus::Ok:
      return "ok";
    case ParseStatus::Truncated:
      return "truncated";
    case ParseStatus::Oversized:
      return "oversized";
    case ParseStatus::Malformed:
      return "malformed";
  }
  return "unknown";
}

std::string Version::text() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build) + "." +
         std::to_string(revision);
}

ParseStatus parse_header(std::span<const std::uint8_t> datagram, Header& header,
                         std::span<const std::uint8_t>& payload) {
  Reader r(datagram);
  header.id = r.get<std::uint16_t>();
  header.payload_bytes = r.get<std::uint16_t>();
  if (r.status() != ParseStatus::Ok) return r.status();
  if (r.remaining() < header.payload_bytes) return ParseStatus::Truncated;
  if (r.remaining() > header.payload_bytes) return ParseStatus::Oversized;
  payload = datagram.subspan(4);
  return ParseStatus::Ok;
}

ParseStatus parse_server_info(std::span<const std::uint8_t> payload, ServerInfo& out) {
  Reader r(payload);
  if (payload.size() < kNameBytes) return ParseStatus::Truncated;
  const auto* name = reinterpret_cast<const char*>(payload.data());
  out.app_name.assign(name, strnlen(name, kNameBytes));
  r.skip(kNameBytes);
  out.app_version = version_bytes(r);
  out.natnet_version = version_bytes(r);
  // The server's clock, data port and multicast group follow in servers since NatNet 3.0.
  if (r.status() == ParseStatus::Ok && r.remaining() >= 8 + 2 + 1 + 4) {
    out.clock_frequency_hz = r.get<std::uint64_t>();
    out.data_port = r.get<std::uint16_t>();
    out.multicast = r.get<std::uint8_t>() != 0;
    for (auto& b : out.multicast_group) b = r.get<std::uint8_t>();
  }
  return r.status();
}

ParseStatus parse_model_definitions(std::span<const std::uint8_t> payload, const Version& v,
                                    ModelDefinitions& out) {
  out = {};
  Reader r(payload);
  const bool sized = v.at_least(4, 1);
  const std::size_t n = r.count(4);
  for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
    const auto type = r.get<std::int32_t>();
    SizedSection section(r, sized);
    if (type == 0) {
      MarkerSetDescription& d = out.marker_sets.emplace_back();
      r.string(d.name);
      const std::size_t markers = r.count(1);
      for (std::size_t m = 0; m < markers && r.status() == ParseStatus::Ok; ++m) {
        r.string(d.marker_names.emplace_back());
      }
    } else if (type == 1) {
      rigid_body_description(r, v, out.rigid_bodies.emplace_back());
    } else if (sized) {
      r.skip(section.declared());  // 4.1 says how long it is: later kinds need no parser here
      ++out.skipped_descriptions;
    } else {
      skip_description(r, v, type);
      ++out.skipped_descriptions;
    }
    section.finish();
  }
  if (r.status() == ParseStatus::Ok && r.remaining() != 0) return ParseStatus::Oversized;
  return r.status();
}

ParseStatus parse_frame(std::span<const std::uint8_t> payload, const Version& v, Frame& f) {
  Reader r(payload);
  const bool sized = v.at_least(4, 1);
  f.frame_number = r.get<std::int32_t>();

  f.marker_sets.clear();
  f.marker_set_positions.clear();
  {
    const std::size_t n = r.count(5);
    SizedSection s(r, sized);
    for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
      MarkerSet& m = f.marker_sets.emplace_back();
      r.string(m.name);
      m.count = r.count(12);
      m.first = f.marker_set_positions.size();
      for (std::size_t k = 0; k < m.count && r.status() == ParseStatus::Ok; ++k) {
        f.marker_set_positions.push_back(r.vec3());
      }
    }
    s.finish();
  }
  f.other_markers.clear();
  {
    const std::size_t n = r.count(12);
    SizedSection s(r, sized);
    for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
      f.other_markers.push_back(r.vec3());
    }
    s.finish();
  }
  f.rigid_bodies.clear();
  {
    const std::size_t n = r.count(kRigidBodyBytes);
    SizedSection s(r, sized);
    for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
      f.rigid_bodies.push_back(rigid_body(r));
    }
    s.finish();
  }
  f.skeletons.clear();
  f.skeleton_bones.clear();
  {
    const std::size_t n = r.count(8);
    SizedSection s(r, sized);
    for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
      Skeleton& k = f.skeletons.emplace_back();
      k.id = r.get<std::int32_t>();
      k.count = r.count(kRigidBodyBytes);
      k.first = f.skeleton_bones.size();
      for (std::size_t b = 0; b < k.count && r.status() == ParseStatus::Ok; ++b) {
        f.skeleton_bones.push_back(rigid_body(r));
      }
    }
    s.finish();
  }
  f.assets = 0;
  if (sized) {  // assets (trained markersets), from 4.1: counted and skipped by their size
    const std::size_t n = r.count(0);
    SizedSection s(r, true);
    f.assets = static_cast<int>(n);
    r.skip(s.declared());
    s.finish();
  }
  f.labeled_markers.clear();
  {
    const std::size_t n = r.count(26);
    SizedSection s(r, sized);
    for (std::size_t i = 0; i < n && r.status() == ParseStatus::Ok; ++i) {
      LabeledMarker m;
      m.id = r.get<std::int32_t>();
      m.position_m = r.vec3();
      m.size_m = r.get<float>();
      m.params = r.get<std::int16_t>();
      m.residual_m = r.get<float>();
      f.labeled_markers.push_back(m);
    }
    s.finish();
  }
  for (int* count : {&f.force_plates, &f.devices}) {
    const std::size_t n = r.count(8);
    SizedSection s(r, sized);
    *count = static_cast<int>(n);
    skip_analog_channels(r, n);
    s.finish();
  }
  f.timecode = r.get<std::uint32_t>();
  f.timecode_sub = r.get<std::uint32_t>();
  f.timestamp_s = r.get<double>();
  f.mid_exposure_ticks = r.get<std::uint64_t>();
  f.data_received_ticks = r.get<std::uint64_t>();
  f.transmit_ticks = r.get<std::uint64_t>();
  f.precision_timestamp_s = f.precision_timestamp_frac = 0;
  if (sized) {
    f.precision_timestamp_s = r.get<std::uint32_t>();
    f.precision_timestamp_frac = r.get<std::uint32_t>();
  }
  f.params = r.get<std::int16_t>();
  if (r.get<std::int32_t>() != 0) r.fail(ParseStatus::Malformed);  // the end-of-data tag
  if (r.status() == ParseStatus::Ok && r.remaining() != 0) return ParseStatus::Oversized;
  return r.status();
}

ParseStatus parse_echo_response(std::span<const std::uint8_t> payload, EchoResponse& out) {
  Reader r(payload);
  out.token = r.get<std::uint64_t>();
  out.server_ticks = r.get<std::uint64_t>();
  if (r.status() == ParseStatus::Ok && r.remaining() != 0) return ParseStatus::Oversized;
  return r.status();
}

namespace {

std::vector<std::uint8_t> message(MessageId id, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out(4 + payload.size());
  const auto id16 = static_cast<std::uint16_t>(id);
  const auto n16 = static_cast<std::uint16_t>(payload.size());
  std::memcpy(out.data(), &id16, 2);
  std::memcpy(out.data() + 2, &n16, 2);
  if (!payload.empty()) std::memcpy(out.data() + 4, payload.data(), payload.size());
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_connect(const Version& requested) {
  // sSender: the client's name and version, then the bitstream version it asks for.
  std::vector<std::uint8_t> sender(kNameBytes + 8, 0);
  const char name[] = "ChaseRig";
  std::memcpy(sender.data(), name, sizeof name);
  const std::array<int, 4> want{requested.major, requested.minor, requested.build,
                                requested.revision};
  for (std::size_t i = 0; i < 4; ++i) {
    sender[kNameBytes + 4 + i] = static_cast<std::uint8_t>(want[i]);
  }
  return message(kConnect, sender);
}

std::vector<std::uint8_t> encode_request(MessageId id) { return message(id, {}); }

std::vector<std::uint8_t> encode_echo_request(std::uint64_t token) {
  std::array<std::uint8_t, 8> p{};
  std::memcpy(p.data(), &token, 8);
  return message(kEchoRequest, p);
}

}  // namespace chaserig::acquisition::natnet
