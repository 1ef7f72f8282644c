// The calibration file: round trip, and a clear error naming the field for each kind of damage.
#include "calibration/calibration_file.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

namespace chaserig::calibration {
namespace {

std::string calibration_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("chaserig_calib_" + name)).string();
}

CalibrationFile sample() {
  CalibrationFile c;
  c.kind = "points";
  Eigen::Affine3d a =
      Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  c.T_screen_from_capture = a.matrix();
  c.rms_mm = 1.25;
  c.residuals_mm = {1.0, 1.5, 1.2};
  c.created = "2026-12-14T01:40:26Z";
  c.device = "points.csv";
  return c;
}

TEST(CalibrationFile, RoundTrips) {
  const std::string path = calibration_path("ok.json");
  write_calibration(path, sample());
  const CalibrationFile back = read_calibration(path);
  EXPECT_EQ(back.kind, "points");
  EXPECT_EQ(back.T_screen_from_capture, sample().T_screen_from_capture);
  EXPECT_EQ(back.residuals_mm, sample().residuals_mm);
  EXPECT_EQ(back.rms_mm, 1.25);
  EXPECT_EQ(back.device, "points.csv");
}

void expect_error_naming(const std::function<void(nlohmann::json&)>& damage,
                         const std::string& field) {
  const std::string path = calibration_path("bad.json");
  write_calibration(path, sample());
  nlohmann::json json = nlohmann::json::parse(std::ifstream(path));
  damage(json);
  std::ofstream(path) << json.dump();
  try {
    read_calibration(path);
    ADD_FAILURE() << "no error for damaged " << field;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(CalibrationFile, NamesTheDamagedField) {
  expect_error_naming([](auto& j) { j["version"] = 2; }, "version");
  expect_error_naming([](auto& j) { j.erase("kind"); }, "kind");
  expect_error_naming([](auto& j) { j["kind"] = "magic"; }, "kind");
  expect_error_naming(
      [](auto& j) {
        j["T_screen_from_capture"][1] = {1, 2, 3};
      },
      "T_screen_from_capture[1]");
  expect_error_naming([](auto& j) { j["T_screen_from_capture"][2][2] = "x"; },
                      "T_screen_from_capture[2][2]");
  expect_error_naming([](auto& j) { j["T_screen_from_capture"][3][0] = 0.5; }, "last row");
  expect_error_naming([](auto& j) { j["T_screen_from_capture"][0][1] = 0.9; }, "not a rotation");
  expect_error_naming([](auto& j) { j["rms_mm"] = -1; }, "rms_mm");
  expect_error_naming([](auto& j) { j["residuals_mm"][1] = nullptr; }, "residuals_mm[1]");
  expect_error_naming([](auto& j) { j.erase("created"); }, "created");
}

TEST(CalibrationFile, NamesTruncatedAndMissingFiles) {
  const std::string path = calibration_path("truncated.json");
  std::ofstream(path) << R"({"version": 1, "kind": "scr)";
  EXPECT_THROW(read_calibration(path), std::runtime_error);
  EXPECT_THROW(read_calibration(calibration_path("missing.json")), std::runtime_error);
}

}  // namespace
}  // namespace chaserig::calibration
