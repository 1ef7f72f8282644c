// Fuzzes the camera drivers' file readers: a raw capture's frame table and STEREO_JSON (the first
// byte picks which).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "acquisition/camera/raw_video.hpp"
#include "acquisition/stereo/stereo_rig.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  try {
    if (data[0] % 2 == 0) {
      const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
      chaserig::acquisition::camera::parse_frame_table(text, "fuzz");
    } else {
      const auto j = nlohmann::json::parse(data + 1, data + size, nullptr, false);
      if (j.is_discarded()) return 0;
      chaserig::acquisition::stereo::stereo_from_json(j, "fuzz");
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
