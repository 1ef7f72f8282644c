// Display geometry: the paper's panel by default, the metre/pixel mapping, and the file checks.
#include "calibration/display_geometry.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fitting/core/errors.hpp"

namespace chaserig::calibration {
namespace {

TEST(DisplayGeometry, DefaultIsThePapersPanel) {
  DisplayGeometry d;
  EXPECT_EQ(d.width_px, 1920);
  EXPECT_EQ(d.height_px, 1080);
  EXPECT_DOUBLE_EQ(d.width_m, 0.8856);
  EXPECT_DOUBLE_EQ(d.height_m, 0.4981);
}

TEST(DisplayGeometry, ScreenFrameToPixels) {
  DisplayGeometry d;
  const auto bl = d.px_from_m(0, 0);  // bottom-left corner of the active area
  EXPECT_DOUBLE_EQ(bl[0], 0);
  EXPECT_DOUBLE_EQ(bl[1], 1080);
  const auto c = d.px_from_m(d.width_m / 2, d.height_m / 2);
  EXPECT_DOUBLE_EQ(c[0], 960);
  EXPECT_DOUBLE_EQ(c[1], 540);
  const auto back = d.m_from_px(123.4, 567.8);
  const auto again = d.px_from_m(back[0], back[1]);
  EXPECT_NEAR(again[0], 123.4, 1e-9);
  EXPECT_NEAR(again[1], 567.8, 1e-9);
}

TEST(DisplayGeometry, FileFieldsAreChecked) {
  const auto d = display_from_json(
      nlohmann::json::parse(
          R"({"width_px": 800, "height_px": 600, "width_m": 0.3, "height_m": 0.225})"),
      "d.json");
  EXPECT_EQ(d.width_px, 800);
  EXPECT_EQ(d.height_px, 600);
  EXPECT_THROW(display_from_json(nlohmann::json::parse(R"({"width_px": 0})"), "d"),
               std::runtime_error);
  EXPECT_THROW(display_from_json(nlohmann::json::parse(R"({"height_m": -1})"), "d"),
               std::runtime_error);
  EXPECT_THROW(display_from_json(nlohmann::json::parse(R"({"width_px": 1.5})"), "d"),
               std::runtime_error);
  EXPECT_THROW(load_display("/nonexistent.json"), std::runtime_error);
}

TEST(DisplayGeometry, AFileMissingAKeyIsRefusedNotCompletedWithTheDefault) {
  const auto full = nlohmann::json::parse(
      R"({"width_px": 800, "height_px": 600, "width_m": 0.3, "height_m": 0.225})");
  for (const char* key : {"width_px", "height_px", "width_m", "height_m"}) {
    auto partial = full;
    partial.erase(key);
    try {
      display_from_json(partial, "lab.json");
      ADD_FAILURE() << "a display without " << key << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("lab.json: missing field '" + std::string(key) + "'"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace chaserig::calibration
