// The NatNet wire format as plain structs, and a pure parser from one UDP datagram's bytes to them
// (NatNet 3.0, 3.1, 4.0, 4.1), written from the protocol the NatNet SDK's packet clients describe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace chaserig::acquisition::natnet {

// Message ids of the NatNet command and data channels.
enum MessageId : std::uint16_t {
  kConnect = 0,
  kServerInfo = 1,
  kRequest = 2,
  kResponse = 3,
  kRequestModelDef = 4,
  kModelDef = 5,
  kRequestFrameOfData = 6,
  kFrameOfData = 7,
  kMessageString = 8,
  kDisconnect = 9,
  kKeepAlive = 10,
  kEchoRequest = 12,
  kEchoResponse = 13,
  kUnrecognizedRequest = 100,
};

// Why a datagram was refused; Ok when it parsed completely.
enum class ParseStatus {
  Ok,
  Truncated,  // a field or section runs past the end of the datagram
  Oversized,  // bytes left over after the message the header announced
  Malformed,  // inconsistent content: a count or 4.1 byte count that does not match
};
const char* to_string(ParseStatus s);

struct Version {
  int major = 0, minor = 0, build = 0, revision = 0;
  bool at_least(int ma, int mi) const { return major > ma || (major == ma && minor >= mi); }
  std::string text() const;  // "4.1.0.0"
};

struct Header {
  std::uint16_t id = 0;
  std::uint16_t payload_bytes = 0;
};

// Splits a datagram into its header and payload; the payload must fill the datagram exactly.
ParseStatus parse_header(std::span<const std::uint8_t> datagram, Header& header,
                         std::span<const std::uint8_t>& payload);

// NAT_SERVERINFO: the sending application and the bitstream version it streams.
struct ServerInfo {
  std::string app_name;
  Version app_version;
  Version natnet_version;
  std::uint64_t clock_frequency_hz = 0;  // of the server's tick timestamps; 0: not sent
  std::uint16_t data_port = 0;
  bool multicast = false;
  std::array<std::uint8_t, 4> multicast_group{};
};
ParseStatus parse_server_info(std::span<const std::uint8_t> payload, ServerInfo& out);

// NAT_MODELDEF: the names of what Motive streams. Other description kinds are skipped.
struct MarkerSetDescription {
  std::string name;
  std::vector<std::string> marker_names;
};
struct RigidBodyDescription {
  std::string name;
  std::int32_t id = 0;
  std::int32_t parent_id = -1;
  std::array<float, 3> offset_m{};
};
struct ModelDefinitions {
  std::vector<MarkerSetDescription> marker_sets;
  std::vector<RigidBodyDescription> rigid_bodies;  // skeleton bones excluded
  int skipped_descriptions = 0;                    // skeletons, force plates, devices, ...
};
ParseStatus parse_model_definitions(std::span<const std::uint8_t> payload, const Version& v,
                                    ModelDefinitions& out);

using Vec3f = std::array<float, 3>;

struct RigidBody {
  std::int32_t id = 0;
  Vec3f position_m{};
  std::array<float, 4> orientation_xyzw{};  // NatNet's order: qx, qy, qz, qw
  float mean_error_m = 0;
  std::int16_t params = 0;
  bool tracking_valid() const { return (params & 0x01) != 0; }
};

struct LabeledMarker {
  std::int32_t id = 0;  // model id << 16 | marker id
  Vec3f position_m{};
  float size_m = 0;
  std::int16_t params = 0;  // bit 0 occluded, 1 point-cloud solved, 2 model solved, ...
  float residual_m = 0;
  bool occluded() const { return (params & 0x01) != 0; }
};

struct MarkerSet {
  std::string name;
  std::size_t first = 0, count = 0;  // into Frame::marker_set_positions
};

struct Skeleton {
  std::int32_t id = 0;
  std::size_t first = 0, count = 0;  // into Frame::skeleton_bones
};

// NAT_FRAMEOFDATA. Parsing into the same Frame again reuses its storage.
struct Frame {
  std::int32_t frame_number = 0;
  std::vector<MarkerSet> marker_sets;
  std::vector<Vec3f> marker_set_positions;
  std::vector<Vec3f> other_markers;  // the legacy unlabelled list
  std::vector<RigidBody> rigid_bodies;
  std::vector<Skeleton> skeletons;
  std::vector<RigidBody> skeleton_bones;
  std::vector<LabeledMarker> labeled_markers;
  int assets = 0, force_plates = 0, devices = 0;  // counted, contents skipped
  std::uint32_t timecode = 0, timecode_sub = 0;
  double timestamp_s = 0;  // seconds since Motive started streaming
  // Server clock ticks (ServerInfo::clock_frequency_hz): camera mid-exposure, data received
  // from the cameras, frame transmitted. From NatNet 3.0.
  std::uint64_t mid_exposure_ticks = 0, data_received_ticks = 0, transmit_ticks = 0;
  std::uint32_t precision_timestamp_s = 0, precision_timestamp_frac = 0;  // from 4.1
  std::int16_t params = 0;  // bit 0 recording, bit 1 tracked models changed
};
ParseStatus parse_frame(std::span<const std::uint8_t> payload, const Version& v, Frame& out);

// NAT_ECHORESPONSE: the client's token echoed and the server's clock at the time it answered.
struct EchoResponse {
  std::uint64_t token = 0;
  std::uint64_t server_ticks = 0;
};
ParseStatus parse_echo_response(std::span<const std::uint8_t> payload, EchoResponse& out);

// Client requests, as they go on the wire.
std::vector<std::uint8_t> encode_connect(const Version& requested);
std::vector<std::uint8_t> encode_request(MessageId id);  // model defs, keep-alive
std::vector<std::uint8_t> encode_echo_request(std::uint64_t token);

}  // namespace chaserig::acquisition::natnet
