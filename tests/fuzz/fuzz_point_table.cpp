// Fuzzes the point-pair table parser, and the registration on whatever table it accepts.
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "calibration/point_registration.hpp"
#include "calibration/point_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  namespace cal = chaserig::calibration;
  try {
    const auto pairs = cal::parse_point_table(in, "fuzz");
    if (pairs.size() <= 64) cal::register_points(pairs);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
