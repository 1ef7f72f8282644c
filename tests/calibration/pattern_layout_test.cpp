// Layout geometry (pixel and screen-metre corners), grid validation and the layout file format.
#include "calibration/pattern_layout.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration/layout_json.hpp"

namespace chaserig::calibration {
namespace {

const DisplayGeometry kDisplay{1920, 1080, 0.96, 0.54};  // 0.5 mm pixels

std::string layout_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("chaserig_layout_" + name)).string();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(PatternLayout, PixelAndScreenFramesAgreeAtTheActiveAreaCorners) {
  const Point2 top_left_edge = kDisplay.m_from_px(0.0, 0.0);
  EXPECT_NEAR(top_left_edge[0], 0.0, 1e-12);
  EXPECT_NEAR(top_left_edge[1], 0.54, 1e-12);
  const Point2 bottom_right_edge = kDisplay.m_from_px(1920.0, 1080.0);
  EXPECT_NEAR(bottom_right_edge[0], 0.96, 1e-12);
  EXPECT_NEAR(bottom_right_edge[1], 0.0, 1e-12);
  const Point2 back =
      kDisplay.px_from_m(kDisplay.m_from_px(12.25, 700.5)[0], kDisplay.m_from_px(12.25, 700.5)[1]);
  EXPECT_NEAR(back[0], 12.25, 1e-9);
  EXPECT_NEAR(back[1], 700.5, 1e-9);
}

TEST(PatternLayout, PlacesTagCornersBottomLeftFirstCounterClockwise) {
  const TagPlacement tag = place_tag(kDisplay, 3, 100, 200, 80);
  EXPECT_EQ(tag.corners_px[0], (Point2{100, 280}));
  EXPECT_EQ(tag.corners_px[1], (Point2{180, 280}));
  EXPECT_EQ(tag.corners_px[2], (Point2{180, 200}));
  EXPECT_EQ(tag.corners_px[3], (Point2{100, 200}));
  EXPECT_NEAR(tag.corners_m[0][0], 0.050, 1e-12);
  EXPECT_NEAR(tag.corners_m[0][1], 0.54 - 0.140, 1e-12);
  EXPECT_NEAR(tag.corners_m[2][0], 0.090, 1e-12);
  EXPECT_NEAR(tag.corners_m[2][1], 0.54 - 0.100, 1e-12);
}

TEST(PatternLayout, GridIsRowMajorFromTheTopLeftAndCentred) {
  const TagFamily family("tag36h11");
  GridSpec grid;
  grid.rows = 2;
  grid.cols = 3;
  grid.tag_px = 160;
  const PatternLayout layout = layout_grid(kDisplay, family, grid);
  ASSERT_EQ(layout.tags.size(), 6u);
  EXPECT_EQ(layout.tags[1].id, 1);
  EXPECT_GT(layout.tags[1].corners_px[3][0], layout.tags[0].corners_px[3][0]);
  EXPECT_GT(layout.tags[3].corners_px[3][1], layout.tags[0].corners_px[3][1]);
  const double width = 3 * 160 + 2 * 40;
  EXPECT_DOUBLE_EQ(layout.tags[0].corners_px[3][0], (1920 - width) / 2);
}

TEST(PatternLayout, FillGridUsesWholeModulesAndFits) {
  const TagFamily family("tag36h11");
  const GridSpec grid = fill_grid(kDisplay, family, 6, 10, 40);
  EXPECT_EQ(grid.tag_px % 8, 0);
  EXPECT_NO_THROW(layout_grid(kDisplay, family, grid));
}

TEST(PatternLayout, RefusesGridsThatDoNotFitOrHaveNoQuietZone) {
  const TagFamily family("tag36h11");
  GridSpec grid;
  grid.rows = 10;
  grid.cols = 10;
  grid.tag_px = 200;
  EXPECT_THROW(layout_grid(kDisplay, family, grid), std::invalid_argument);
  grid.tag_px = 80;
  grid.gap_px = 5;
  EXPECT_THROW(layout_grid(kDisplay, family, grid), std::invalid_argument);
  grid.gap_px = 20;
  grid.first_id = 580;
  EXPECT_THROW(layout_grid(kDisplay, family, grid), std::invalid_argument);
}

TEST(LayoutJson, RoundTripsTheIssueFourFormat) {
  const TagFamily family("tag36h11");
  GridSpec grid;
  grid.rows = 2;
  grid.cols = 2;
  grid.tag_px = 160;
  const PatternLayout layout = layout_grid(kDisplay, family, grid);
  const std::string path = layout_path("roundtrip.json");
  write_layout(path, layout);
  const auto json = nlohmann::json::parse(std::ifstream(path));
  EXPECT_EQ(json["display"]["width_px"], 1920);
  EXPECT_EQ(json["family"], "tag36h11");
  EXPECT_EQ(json["tags"][0]["corners_px"].size(), 4u);
  const PatternLayout back = read_layout(path);
  ASSERT_EQ(back.tags.size(), 4u);
  EXPECT_EQ(back.tags[3].id, 3);
  EXPECT_EQ(back.tags[3].corners_px, layout.tags[3].corners_px);
  EXPECT_EQ(back.tags[3].corners_m, layout.tags[3].corners_m);
}

void expect_error_naming(const std::string& text, const std::string& field) {
  const std::string path = layout_path("bad.json");
  write_text(path, text);
  try {
    read_layout(path);
    ADD_FAILURE() << "no error for " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(LayoutJson, NamesTheBadField) {
  const std::string display =
      R"("display": {"width_px": 10, "height_px": 10, "width_m": 1, "height_m": 1})";
  const std::string tag =
      R"({"id": 1, "corners_px": [[0,0],[1,0],[1,1],[0,1]], "corners_m": [[0,0],[1,0],[1,1],[0,1]]})";
  expect_error_naming("{", "not valid JSON");
  expect_error_naming(R"({"family": "tag36h11", "tags": []})", "display");
  expect_error_naming("{" + display + R"(, "family": "tag36h11", "tags": [{"id": 1}]})",
                      "tags[0].corners_px");
  expect_error_naming("{" + display + R"(, "family": "nope", "tags": []})", "nope");
  expect_error_naming(
      "{" + display + R"(, "family": "tag36h11", "tags": [)" + tag + "," + tag + "]}",
      "appears twice");
  expect_error_naming(R"({"display": {"width_px": "x"}})", "display: field 'width_px'");
}

}  // namespace
}  // namespace chaserig::calibration
