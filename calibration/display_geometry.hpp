// A display's active area (or a printed sheet) in pixels and metres, and the mapping between the
// screen frame (metres, origin bottom-left, y up) and pixels (origin top-left, v down).
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace chaserig::calibration {

// Defaults: the paper's 40-inch 16:9 panel (Sony KDL-40V2500).
struct DisplayGeometry {
  int width_px = 1920;
  int height_px = 1080;
  double width_m = 0.8856;
  double height_m = 0.4981;

  // Pixel coordinates are continuous, as libapriltag 3.3 reports corners: (0, 0) is the top-left
  // corner of the top-left pixel, so pixel (i, j) spans [i, i+1] x [j, j+1], its centre is
  // (i + 0.5, j + 0.5) and the active area spans [0, width_px] x [0, height_px]. (Camera images
  // use OpenCV's convention instead, pixel centres at integers: see TagDetection.)
  std::array<double, 2> px_from_m(double x_m, double y_m) const;
  std::array<double, 2> m_from_px(double u_px, double v_px) const;
  std::array<double, 2> centre_m() const { return {width_m / 2, height_m / 2}; }
};

// JSON: {"width_px", "height_px", "width_m", "height_m"}, all four required; a missing key or a
// bad value throws InputError naming `where` and the field.
DisplayGeometry display_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json display_to_json(const DisplayGeometry& d);
DisplayGeometry load_display(const std::filesystem::path& path);

}  // namespace chaserig::calibration
