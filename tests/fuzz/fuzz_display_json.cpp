// Fuzzes the display geometry reader.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "calibration/display_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const auto d = chaserig::calibration::display_from_json(j, "fuzz");
    d.px_from_m(0.1, 0.1);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
