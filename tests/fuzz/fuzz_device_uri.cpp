// Fuzzes device URI parsing and the declared options of every built-in driver: any input is
// resolved or refused with std::invalid_argument, never a crash.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "acquisition/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto device = chaserig::acquisition::resolve_device(text);
    for (const auto& o : device.scheme->options) {
      if (!o.fallback) continue;
      if (o.type == chaserig::acquisition::OptionType::Number) device.options.number(o.name);
      if (o.type == chaserig::acquisition::OptionType::Integer) device.options.integer(o.name);
      if (o.type == chaserig::acquisition::OptionType::Choice) device.options.text(o.name);
    }
    device.paced_by_world();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
