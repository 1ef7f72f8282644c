// The calibration file CALIB_JSON and the transform it carries: {"version": 1, "kind": "screen" |
// "points", "T_screen_from_capture": 4x4 (metres), "rms_mm", "residuals_mm": [...], "created",
// "device"}. `chaserig run --calibration` maps every capture-frame sample through apply().
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fitting/core/vec3.hpp"

namespace chaserig::calibration {

struct CalibrationFile {
  int version = 1;
  std::string kind;  // "screen" (camera pose from on-screen tags) or "points" (point registration)
  // p_screen = T * [p_capture; 1]. Its 3x3 block is a rotation times a positive scale (scale 1
  // unless the points registration was asked to estimate one); its last row is 0 0 0 1.
  Eigen::Matrix4d T_screen_from_capture = Eigen::Matrix4d::Identity();
  double rms_mm = 0.0;
  std::vector<double> residuals_mm;
  std::string created;  // ISO 8601 UTC, e.g. 2026-12-14T01:40:26Z
  std::string device;   // what was calibrated: a device URI, or the input files
};

// Reads and validates; throws InputError naming the file and the field.
CalibrationFile read_calibration(const std::string& path);
// The same checks on JSON already parsed; `where` names it in messages.
CalibrationFile calibration_from_json(const nlohmann::json& json, const std::string& where);
// Written atomically (a crash leaves the old file or the new one); throws OutputError.
void write_calibration(const std::string& path, const CalibrationFile& calibration);

// The current UTC time as ISO 8601, for `created`.
std::string utc_now_iso8601();

// The scale of T's 3x3 block (1 for a rigid transform).
double transform_scale(const Eigen::Matrix4d& T);

inline Vec3 apply(const Eigen::Matrix4d& T, const Vec3& p) {
  return {T(0, 0) * p[0] + T(0, 1) * p[1] + T(0, 2) * p[2] + T(0, 3),
          T(1, 0) * p[0] + T(1, 1) * p[1] + T(1, 2) * p[2] + T(1, 3),
          T(2, 0) * p[0] + T(2, 1) * p[1] + T(2, 2) * p[2] + T(2, 3)};
}

}  // namespace chaserig::calibration
