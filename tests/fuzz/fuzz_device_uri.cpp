// Fuzzes device URI parsing and the typed option getters: any input is parsed or refused with
// std::invalid_argument, never a crash.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "acquisition/device_uri.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto uri = chaserig::acquisition::DeviceUri::parse(text);
    uri.get_double("rate", 1.0, 0.0, 1e6);
    uri.get_int("seed", 1, 0, INT64_MAX);
    uri.get_string("model", "");
    uri.get_choice("pace", {"asap", "realtime"});
    uri.check_known({"rate", "seed", "model", "pace"});
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
