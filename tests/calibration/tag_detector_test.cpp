// Tag rendering and detection: drawn tags decode to their ids with corners where the layout puts
// them (order and pixel convention), other families work, and real photos match libapriltag's own
// reference corners.
#include "calibration/tag_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <string>

#include "calibration/pattern_layout.hpp"
#include "calibration/tag_render.hpp"

namespace chaserig::calibration {
namespace {

PatternLayout small_grid(const std::string& family_name, int tag_px) {
  const TagFamily family(family_name);
  GridSpec grid;
  grid.rows = 2;
  grid.cols = 3;
  grid.tag_px = tag_px;
  grid.gap_px = tag_px;  // reversed-border families need their whole outer ring
  grid.first_id = 5;
  return layout_grid(DisplayGeometry{480, 360, 0.48, 0.36}, family, grid);
}

TEST(TagRender, ModulesAreTheFamilyBitmapWithBlackBorderAndWhiteRing) {
  const TagFamily family("tag36h11");
  const cv::Mat modules = tag_modules(family, 0);
  ASSERT_EQ(modules.rows, 10);
  ASSERT_EQ(modules.cols, 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(modules.at<uint8_t>(0, i), 255);
    EXPECT_EQ(modules.at<uint8_t>(9, i), 255);
  }
  for (int i = 1; i < 9; ++i) {
    EXPECT_EQ(modules.at<uint8_t>(1, i), 0);
    EXPECT_EQ(modules.at<uint8_t>(i, 8), 0);
  }
  EXPECT_THROW(tag_modules(family, family.code_count()), std::out_of_range);
}

TEST(TagRender, WholeModuleSizesDrawCrispPixels) {
  const TagFamily family("tag36h11");
  cv::Mat canvas(100, 100, CV_8UC1, cv::Scalar(128));
  draw_tag(canvas, family, 7, 20.0, 30.0, 40.0);  // border on pixels 20..59, 5 px modules
  cv::Mat unique;
  for (int v = 0; v < 100; ++v) {
    for (int u = 0; u < 100; ++u) {
      const int value = canvas.at<uint8_t>(v, u);
      ASSERT_TRUE(value == 0 || value == 255 || value == 128) << u << "," << v;
    }
  }
  EXPECT_EQ(canvas.at<uint8_t>(29, 20), 255);  // quiet ring above the border
  EXPECT_EQ(canvas.at<uint8_t>(30, 20), 0);    // border's top-left pixel
  EXPECT_EQ(canvas.at<uint8_t>(69, 59), 0);    // border's bottom-right pixel
  EXPECT_EQ(canvas.at<uint8_t>(70, 60), 255);
  EXPECT_EQ(canvas.at<uint8_t>(75, 65), 128);  // outside the bitmap, untouched
}

class DetectFamily : public ::testing::TestWithParam<std::string> {};

TEST_P(DetectFamily, DetectsDrawnTagsAtTheLayoutCornersInLibapriltagOrder) {
  const PatternLayout layout = small_grid(GetParam(), 60);
  cv::Mat image = render_layout(layout);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
  DetectorOptions options;
  options.family = GetParam();
  options.decimate = 1.0;
  options.max_hamming = 0;  // no decode table to build: tagStandard41h12's takes a second
  const auto detections = TagDetector(options).detect(image);
  ASSERT_EQ(detections.size(), layout.tags.size());
  for (const auto& det : detections) {
    const TagPlacement* tag = layout.find(det.id);
    ASSERT_NE(tag, nullptr) << det.id;
    for (size_t k = 0; k < 4; ++k) {
      // Axis-aligned edges are libapriltag's worst case: up to 0.21 px measured here.
      // Layout pixels are continuous (libapriltag's convention), detections OpenCV's.
      EXPECT_NEAR(det.corners_px[k].x + kAprilTagToOpenCvPx, tag->corners_px[k][0], 0.25)
          << det.id << " corner " << k;
      EXPECT_NEAR(det.corners_px[k].y + kAprilTagToOpenCvPx, tag->corners_px[k][1], 0.25)
          << det.id << " corner " << k;
    }
    // Corner 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left for an upright tag.
    EXPECT_LT(det.corners_px[0].x, det.corners_px[1].x);
    EXPECT_GT(det.corners_px[1].y, det.corners_px[2].y);
    EXPECT_GT(det.corners_px[2].x, det.corners_px[3].x);
    EXPECT_LT(det.corners_px[3].y, det.corners_px[0].y);
  }
}

INSTANTIATE_TEST_SUITE_P(Families, DetectFamily,
                         ::testing::Values("tag36h11", "tag25h9", "tagStandard41h12"));

TEST(TagDetector, FindsNothingInAnImageWithoutTags) {
  cv::Mat image(240, 320, CV_8UC1, cv::Scalar(200));
  cv::circle(image, {160, 120}, 50, cv::Scalar(20), -1);
  cv::rectangle(image, {20, 20}, {80, 80}, cv::Scalar(0), -1);
  EXPECT_TRUE(TagDetector().detect(image).empty());
}

TEST(TagDetector, RefusesBadImagesAndOptions) {
  EXPECT_THROW(TagDetector().detect(cv::Mat(10, 10, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(TagDetector().detect(cv::Mat()), std::invalid_argument);
  DetectorOptions options;
  options.family = "tag99h1";
  EXPECT_THROW(TagDetector{options}, std::runtime_error);
  EXPECT_THROW(read_gray_image("/nonexistent.png"), std::runtime_error);
}

TEST(TagDetector, ThreadsDoNotChangeTheResult) {
  const PatternLayout layout = small_grid("tag36h11", 64);
  const cv::Mat image = render_layout(layout);
  DetectorOptions two;
  two.threads = 2;
  const auto a = TagDetector().detect(image);
  const auto b = TagDetector(two).detect(image);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].corners_px, b[i].corners_px);
  }
}

// Reference corners from AprilRobotics/apriltag's test suite (v3.4.0 file format:
// "index, id, (x0 y0), (x1 y1), (x2 y2), (x3 y3)"), in libapriltag's convention.
struct Reference {
  int id;
  std::array<cv::Point2d, 4> corners;
};

std::vector<Reference> read_reference(const std::string& path) {
  std::ifstream in(path);
  std::vector<Reference> out;
  const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), number);
         it != std::sregex_iterator(); ++it) {
      v.push_back(std::stod(it->str()));
    }
    if (v.size() != 10) continue;
    Reference r{static_cast<int>(v[1]), {}};
    for (size_t k = 0; k < 4; ++k) r.corners[k] = {v[2 + 2 * k], v[3 + 2 * k]};
    out.push_back(r);
  }
  return out;
}

class RealPhoto : public ::testing::TestWithParam<std::string> {};

TEST_P(RealPhoto, MatchesLibapriltagReferenceCorners) {
  const std::string base =
      std::string(CHASERIG_SHARED_DATA) + "/real/apriltag-photos/" + GetParam();
  const auto reference = read_reference(base + ".expected-v3.4.0.txt");
  ASSERT_FALSE(reference.empty());
  const auto detections = TagDetector().detect(read_gray_image(base + ".jpg"));
  ASSERT_EQ(detections.size(), reference.size());
  double worst = 0.0;
  for (const auto& ref : reference) {
    // All tags are id 0: pair each reference with the detection whose corner 0 is nearest.
    const TagDetection* best = nullptr;
    double best_d = 1e9;
    for (const auto& det : detections) {
      const double d =
          cv::norm(det.corners_px[0] + cv::Point2d(kAprilTagToOpenCvPx, kAprilTagToOpenCvPx) -
                   ref.corners[0]);
      if (det.id == ref.id && d < best_d) {
        best_d = d;
        best = &det;
      }
    }
    ASSERT_NE(best, nullptr);
    for (size_t k = 0; k < 4; ++k) {
      const cv::Point2d ours =
          best->corners_px[k] + cv::Point2d(kAprilTagToOpenCvPx, kAprilTagToOpenCvPx);
      worst = std::max(
          {worst, std::abs(ours.x - ref.corners[k].x), std::abs(ours.y - ref.corners[k].y)});
    }
  }
  std::printf("%s: %zu tags, worst corner difference %.3f px\n", GetParam().c_str(),
              detections.size(), worst);
  // Upstream's own test allows 0.1 px with its pjpeg decoder; OpenCV's JPEG decoder differs
  // slightly (worst 0.099 px measured).
  EXPECT_LT(worst, 0.12);
}

INSTANTIATE_TEST_SUITE_P(AprilTagTestSuite, RealPhoto,
                         ::testing::Values("33369213973_9d9bb4cc96_c", "34085369442_304b6bafd9_c",
                                           "34139872896_defdb2f8d9_c"));

}  // namespace
}  // namespace chaserig::calibration
