// libFuzzer target: any datagram through the NatNet parser, read as every supported version
// (header, server info, model definitions, frame, echo response); none may crash or over-read.
#include <cstddef>
#include <cstdint>

#include "acquisition/natnet/natnet_packet.hpp"

namespace nn = chaserig::acquisition::natnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> datagram(data, size);
  nn::Header h;
  std::span<const std::uint8_t> payload;
  if (nn::parse_header(datagram, h, payload) != nn::ParseStatus::Ok) payload = datagram;
  static nn::Frame frame;  // reused, as the driver reuses it
  nn::ServerInfo info;
  nn::EchoResponse echo;
  (void)nn::parse_server_info(payload, info);
  (void)nn::parse_echo_response(payload, echo);
  for (const nn::Version v : {nn::Version{3, 0, 0, 0}, nn::Version{3, 1, 0, 0},
                              nn::Version{4, 0, 0, 0}, nn::Version{4, 1, 0, 0}}) {
    nn::ModelDefinitions models;
    (void)nn::parse_model_definitions(payload, v, models);
    (void)nn::parse_frame(payload, v, frame);
  }
  return 0;
}
