// Fuzzes the model JSON reader: valid models load, everything else is one std::runtime_error.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/model_params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const auto m = chaserig::fitting::model_from_json(j, "fuzz");
    chaserig::fitting::model_to_json(m);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
