// Fuzzes the calibration readers on JSON: CALIB_JSON, CAMERA_JSON and the tag layout (first byte
// picks which), and applies whatever calibration is accepted.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "calibration/calibration_file.hpp"
#include "calibration/camera_model.hpp"
#include "calibration/layout_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto j = nlohmann::json::parse(data + 1, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  namespace cal = chaserig::calibration;
  try {
    switch (data[0] % 3) {
      case 0: {
        const cal::CalibrationFile f = cal::calibration_from_json(j, "fuzz");
        cal::apply(f.T_screen_from_capture, {0.1, 0.2, 0.3});
        break;
      }
      case 1:
        cal::camera_from_json(j, "fuzz");
        break;
      default:
        cal::layout_from_json(j, "fuzz");
        break;
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
