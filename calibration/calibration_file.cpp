// Calibration file reading with validation of every field, and writing.
#include "calibration/calibration_file.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <ctime>

#include "fitting/core/json_file.hpp"

namespace chaserig::calibration {
namespace jf = chaserig::json;

double transform_scale(const Eigen::Matrix4d& T) {
  return std::cbrt(T.topLeftCorner<3, 3>().determinant());
}

CalibrationFile read_calibration(const std::string& path) {
  return calibration_from_json(read_json_file(path), path);
}

CalibrationFile calibration_from_json(const nlohmann::json& json, const std::string& path) {
  CalibrationFile out;
  out.version = jf::integer(jf::member(json, "version", path), path + ": version");
  if (out.version != 1) {
    throw InputError(path + ": version: " + std::to_string(out.version) +
                     " is not supported (expected 1)");
  }
  out.kind = jf::string(jf::member(json, "kind", path), path + ": kind");
  if (out.kind != "screen" && out.kind != "points") {
    throw InputError(path + ": kind: '" + out.kind + "' (expected screen or points)");
  }
  const std::string tw = path + ": T_screen_from_capture";
  const auto& t = jf::array(jf::member(json, "T_screen_from_capture", path), 4, tw);
  for (int r = 0; r < 4; ++r) {
    const std::string at = tw + "[" + std::to_string(r) + "]";
    jf::array(t[static_cast<size_t>(r)], 4, at);
    for (int c = 0; c < 4; ++c) {
      out.T_screen_from_capture(r, c) = jf::number(
          t[static_cast<size_t>(r)][static_cast<size_t>(c)], at + "[" + std::to_string(c) + "]");
    }
  }
  const Eigen::Matrix4d& T = out.T_screen_from_capture;
  if (T.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw InputError(tw + ": last row must be [0, 0, 0, 1]");
  }
  const double scale = transform_scale(T);
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>() / scale;
  if (!(scale > 0) || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6) {
    throw InputError(tw + ": the 3x3 block is not a rotation times a positive scale");
  }
  out.rms_mm = jf::number(jf::member(json, "rms_mm", path), path + ": rms_mm");
  if (out.rms_mm < 0) throw InputError(path + ": rms_mm: must not be negative");
  const auto& residuals =
      jf::array(jf::member(json, "residuals_mm", path), path + ": residuals_mm");
  for (size_t i = 0; i < residuals.size(); ++i) {
    out.residuals_mm.push_back(
        jf::number(residuals[i], path + ": residuals_mm[" + std::to_string(i) + "]"));
  }
  out.created = jf::string(jf::member(json, "created", path), path + ": created");
  out.device = jf::string(jf::member(json, "device", path), path + ": device");
  return out;
}

void write_calibration(const std::string& path, const CalibrationFile& calibration) {
  nlohmann::json t = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    const auto& T = calibration.T_screen_from_capture;
    t.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  }
  write_json_atomically(path, {{"version", calibration.version},
                               {"kind", calibration.kind},
                               {"T_screen_from_capture", t},
                               {"rms_mm", calibration.rms_mm},
                               {"residuals_mm", calibration.residuals_mm},
                               {"created", calibration.created},
                               {"device", calibration.device}});
}

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace chaserig::calibration
