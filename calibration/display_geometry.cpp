// Display geometry: pixel/metre mapping and its validated JSON file.
#include "calibration/display_geometry.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::calibration {

std::array<double, 2> DisplayGeometry::px_from_m(double x_m, double y_m) const {
  return {x_m / width_m * width_px, (1.0 - y_m / height_m) * height_px};
}

std::array<double, 2> DisplayGeometry::m_from_px(double u_px, double v_px) const {
  return {u_px / width_px * width_m, (1.0 - v_px / height_px) * height_m};
}

DisplayGeometry display_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": a display must be a JSON object");
  DisplayGeometry d;
  // Every key is required: completing a file with the default panel's values would give it the
  // wrong size or non-square pixels without a word.
  auto required = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) {
      throw InputError(where + ": missing field '" + key +
                       "' (a display needs width_px, height_px, width_m and height_m)");
    }
    return j.at(key);
  };
  auto pixels = [&](const char* key, int& out) {
    const auto& v = required(key);
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 100000) {
      throw InputError(where + ": field '" + key + "' must be a whole number of pixels " +
                       "in [1, 100000], got " + v.dump());
    }
    out = v.get<int>();
  };
  auto metres = [&](const char* key, double& out) {
    const auto& v = required(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0.0 ||
        v.get<double>() > 100.0) {
      throw InputError(where + ": field '" + key + "' must be a length in metres in " +
                       "(0, 100], got " + v.dump());
    }
    out = v.get<double>();
  };
  pixels("width_px", d.width_px);
  pixels("height_px", d.height_px);
  metres("width_m", d.width_m);
  metres("height_m", d.height_m);
  return d;
}

nlohmann::json display_to_json(const DisplayGeometry& d) {
  return {{"width_px", d.width_px},
          {"height_px", d.height_px},
          {"width_m", d.width_m},
          {"height_m", d.height_m}};
}

DisplayGeometry load_display(const std::filesystem::path& path) {
  return display_from_json(read_json_file(path), path.string());
}

}  // namespace chaserig::calibration
