// Fuzzes reading a FIT_JSON back for the model fit, and the model fit on whatever it accepts.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/fit_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    auto session = chaserig::fitting::session_from_fit_json(j, "fuzz");
    chaserig::fitting::fit_model({session});
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
