// The calibration pattern decodes with libapriltag itself (not our own reader) to the layout's
// ids and corners, after a round trip through the PNG file.
#include "stimulus/tag_pattern.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "stimulus/image.hpp"

namespace chaserig::stimulus {
namespace {

struct Detected {
  std::array<Point2, 4> corners;  // libapriltag's own coordinates
};

std::map<int, Detected> detect(const GreyImage& g) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* det = apriltag_detector_create();
  apriltag_detector_add_family(det, family);
  det->quad_decimate = 2.0f;
  det->nthreads = 1;
  image_u8_t* im = image_u8_create(static_cast<unsigned>(g.width), static_cast<unsigned>(g.height));
  for (int v = 0; v < g.height; ++v) {
    for (int u = 0; u < g.width; ++u) im->buf[v * im->stride + u] = g.at(u, v);
  }
  zarray_t* found = apriltag_detector_detect(det, im);
  std::map<int, Detected> out;
  for (int k = 0; k < zarray_size(found); ++k) {
    apriltag_detection_t* d;
    zarray_get(found, k, &d);
    Detected r;
    for (int c = 0; c < 4; ++c) r.corners[c] = {d->p[c][0], d->p[c][1]};
    out[d->id] = r;
  }
  apriltag_detections_destroy(found);
  image_u8_destroy(im);
  apriltag_detector_destroy(det);
  tag36h11_destroy(family);
  return out;
}

double worst_corner_error_px(const TagPattern& p, const std::map<int, Detected>& found) {
  double worst = 0.0;
  for (const auto& t : p.tags) {
    const Detected& d = found.at(t.id);
    for (int c = 0; c < 4; ++c) {
      // libapriltag and the layout file share the continuous pixel convention.
      worst = std::max(worst, std::hypot(d.corners[c][0] - t.corners_px[c][0],
                                         d.corners[c][1] - t.corners_px[c][1]));
    }
  }
  return worst;
}

TEST(TagPattern, DefaultGridFillsTheDisplayAndDecodesFromThePng) {
  const calibration::DisplayGeometry d;  // 1920 x 1080
  const TagPattern p = make_tag_grid(d, {});
  EXPECT_EQ(p.tags.size(), 28u);  // 4 rows x 7 columns
  const auto png = std::filesystem::path(CHASERIG_BINARY_DIR) / "tag_pattern_test.png";
  write_grey_png(png, p.image);
  const GreyImage back = read_grey_png(png);
  ASSERT_EQ(back.pixels, p.image.pixels);
  const auto found = detect(back);
  ASSERT_EQ(found.size(), p.tags.size());
  for (const auto& t : p.tags) ASSERT_TRUE(found.count(t.id)) << "tag " << t.id;
  EXPECT_LT(worst_corner_error_px(p, found), 0.5);
  std::filesystem::remove(png);
}

TEST(TagPattern, GivenTagSizeAndCountsAreHonoured) {
  calibration::DisplayGeometry d;
  d.width_px = 1280;
  d.height_px = 800;
  d.width_m = 0.30;
  d.height_m = 0.1875;
  TagGridOptions o;
  o.rows = 2;
  o.cols = 3;
  o.tag_mm = 40.0;
  const TagPattern p = make_tag_grid(d, o);
  ASSERT_EQ(p.tags.size(), 6u);
  const double pitch_mm = 1e3 * d.width_m / d.width_px;
  for (const auto& t : p.tags) {
    EXPECT_NEAR((t.corners_m[1][0] - t.corners_m[0][0]) * 1e3, 40.0, pitch_mm * 8);
    EXPECT_NEAR(t.corners_m[2][1] - t.corners_m[1][1], t.corners_m[1][0] - t.corners_m[0][0],
                1e-12);
  }
  const auto found = detect(p.image);
  ASSERT_EQ(found.size(), 6u);
  EXPECT_LT(worst_corner_error_px(p, found), 0.5);
}

TEST(TagPattern, CornersMetresAreTheScreenFrame) {
  const calibration::DisplayGeometry d;
  const TagPattern p = make_tag_grid(d, {});
  for (const auto& t : p.tags) {
    // Corner 0 is bottom-left: smallest x, smallest y (y up in the screen frame).
    EXPECT_LT(t.corners_m[0][0], t.corners_m[1][0]);
    EXPECT_LT(t.corners_m[1][1], t.corners_m[2][1]);
    EXPECT_NEAR(t.corners_m[3][0], t.corners_m[0][0], 1e-12);
  }
  const nlohmann::json j = layout_to_json(p);
  EXPECT_EQ(j["family"], "tag36h11");
  EXPECT_EQ(j["display"]["width_px"], 1920);
  EXPECT_EQ(j["tags"][0]["corners_px"].size(), 4u);
  EXPECT_EQ(j["tags"][0]["corners_m"][0].size(), 2u);
}

TEST(TagPattern, GridThatDoesNotFitIsRefusedByName) {
  TagGridOptions o;
  o.rows = 20;
  o.cols = 20;
  o.tag_mm = 100.0;
  try {
    make_tag_grid(calibration::DisplayGeometry{}, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
  }
}

TEST(TagPattern, GridReachingTheBoardsIdsIsRefused) {
  // 5 mm tags fill a 40-inch display with far more than the pattern's 300 ids.
  TagGridOptions o;
  o.tag_mm = 5.0;
  try {
    make_tag_grid(calibration::DisplayGeometry{}, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the pattern has ids 0-299"), std::string::npos)
        << e.what();
  }
  o.tag_mm.reset();
  o.rows = 15;
  o.cols = 20;  // exactly ids 0-299
  EXPECT_EQ(make_tag_grid(calibration::DisplayGeometry{}, o).tags.back().id, 299);
}

}  // namespace
}  // namespace chaserig::stimulus
