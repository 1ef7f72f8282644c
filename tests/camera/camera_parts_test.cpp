// The camera driver's parts on rendered frames: the blob detector's sub-pixel centre and gates,
// the colour mode, the tracker's window and its refusal to invent a marker, the AprilTag marker,
// the plane projector against the renderer's geometry, and the raw video's table and sidecar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "acquisition/camera/blob_detector.hpp"
#include "acquisition/camera/frame_stamper.hpp"
#include "acquisition/camera/marker_tracker.hpp"
#include "acquisition/camera/plane_projector.hpp"
#include "acquisition/camera/raw_video.hpp"
#include "acquisition/camera/tag_marker_detector.hpp"
#include "calibration/tag_render.hpp"
#include "camera_scene.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition::camera {
namespace {

using camera_test::Disc;
using camera_test::SceneRenderer;

FrameMapping mapping_of(const Eigen::Matrix4d& T) {
  FrameMapping m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.m[r][c] = T(r, c);
  return m;
}

// Where the renderer's camera sees a point of the plane (distorted pixels).
cv::Point2d pixel_of(const camera_test::SceneOptions& o, double x, double y) {
  const Eigen::Matrix4d T = o.T_screen_from_camera.inverse();
  const Eigen::Vector3d p =
      T.topLeftCorner<3, 3>() * Eigen::Vector3d(x, y, o.plane_m) + T.topRightCorner<3, 1>();
  std::vector<cv::Point2d> out;
  cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(), cv::Vec3d(),
                    o.camera.K, o.camera.dist, out);
  return out[0];
}

TEST(BlobDetector, FindsARenderedDiscsCentreToATenthOfAPixel) {
  SceneRenderer scene(camera_test::default_scene());
  BlobDetector blob;
  double worst = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double x = 0.05 + 0.02 * i, y = 0.08 + 0.007 * i;
    const cv::Mat frame = scene.render(Disc{{x, y}});
    const auto hit = blob.find(frame, {0, 0, frame.cols, frame.rows}, {});
    ASSERT_TRUE(hit) << i;
    // The projected centre of a small disc is where its image's centroid lies, to ~0.01 px.
    const cv::Point2d truth = pixel_of(scene.options(), x, y);
    worst = std::max(worst, std::hypot(hit->centre_px.x - truth.x, hit->centre_px.y - truth.y));
  }
  EXPECT_LT(worst, 0.1);
}

TEST(BlobDetector, GatesRejectWhatIsNotAMarker) {
  cv::Mat frame(200, 300, CV_8UC3, cv::Scalar(20, 20, 20));
  cv::line(frame, {10, 100}, {290, 104}, cv::Scalar(255, 255, 255), 3);  // a bright cable
  cv::circle(frame, {150, 30}, 1, cv::Scalar(255, 255, 255), -1);        // a speck
  cv::circle(frame, {150, 150}, 90, cv::Scalar(255, 255, 255), -1);      // a lamp
  BlobDetector blob;
  EXPECT_FALSE(blob.find(frame, {0, 0, 300, 200}, {}));
  cv::circle(frame, {40, 40}, 6, cv::Scalar(250, 250, 250), -1, cv::LINE_AA);
  const auto hit = blob.find(frame, {0, 0, 300, 200}, {});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->centre_px.x, 40, 0.05);
  EXPECT_NEAR(hit->centre_px.y, 40, 0.05);
}

TEST(BlobDetector, ColourModeFindsTheHueAndWrapsAroundRed) {
  cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::circle(frame, {40, 60}, 8, cv::Scalar(40, 200, 40), -1);   // green
  cv::circle(frame, {120, 60}, 8, cv::Scalar(30, 30, 220), -1);  // red
  BlobOptions green;
  green.hue_deg = parse_hue_range("100-140", "test");
  auto hit = BlobDetector(green).find(frame, {0, 0, 160, 120}, {});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->centre_px.x, 40, 0.5);
  BlobOptions red;
  red.hue_deg = parse_hue_range("340-20", "test");
  hit = BlobDetector(red).find(frame, {0, 0, 160, 120}, {});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->centre_px.x, 120, 0.5);
  EXPECT_THROW(parse_hue_range("100", "camera:x"), std::invalid_argument);
  EXPECT_THROW(parse_hue_range("100-400", "camera:x"), std::invalid_argument);
}

TEST(MarkerTracker, SearchesTheWindowAndNeverInventsAMarker) {
  auto options = camera_test::default_scene();
  options.fixed.push_back(Disc{{0.45, 0.27}, 0.03});  // a larger bright thing in a corner
  SceneRenderer scene(options);
  const double size_px = 560 * 0.010 / 0.6;
  MarkerTracker tracker(std::make_unique<BlobDetector>(), true, size_px);
  int found = 0;
  for (int i = 0; i < 60; ++i) {
    const bool hidden = i >= 30 && i < 35;
    const double x = 0.1 + 0.005 * i, y = 0.12 + 0.002 * i;
    const auto hit =
        tracker.track(scene.render(hidden ? std::nullopt : std::optional(Disc{{x, y}})), i / 60.0);
    if (hidden) {
      EXPECT_FALSE(hit) << "frame " << i << ": the marker is hidden, the distractor is not it";
      continue;
    }
    ASSERT_TRUE(hit) << i;
    ++found;
    const cv::Point2d truth = pixel_of(scene.options(), x, y);
    EXPECT_LT(std::hypot(hit->centre_px.x - truth.x, hit->centre_px.y - truth.y), 0.2) << i;
  }
  EXPECT_EQ(found, 55);
  // Once tracking, the window finds it; the whole frame is searched at the start, while
  // hidden, and once it is back.
  EXPECT_GE(tracker.stats().window_hits, 52u);
  EXPECT_LE(tracker.stats().full_frame_searches, 8u);
}

TEST(TagMarkerDetector, FindsTheFingertipTagsCentre) {
  const calibration::TagFamily family("tag36h11");
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(200));
  calibration::draw_tag(grey, family, 7, 300.25, 200.5, 40.0);
  calibration::draw_tag(grey, family, 3, 60, 60, 40.0);
  TagMarkerOptions options;
  options.id = 7;
  TagMarkerDetector tags(options);
  const auto hit = tags.find(grey, {0, 0, 640, 480}, {});
  ASSERT_TRUE(hit);
  // The border square spans [300.25, 340.25] in continuous pixels: centre 320.25, OpenCV 319.75.
  EXPECT_NEAR(hit->centre_px.x, 319.75, 0.05);
  EXPECT_NEAR(hit->centre_px.y, 220.0, 0.05);
  EXPECT_NEAR(hit->size_px, 40.0, 0.2);
  options.id = 11;
  EXPECT_FALSE(TagMarkerDetector(options).find(grey, {0, 0, 640, 480}, {}));
  // Drawn flat in the image, the tag faces the camera upright: its x is the camera's x, its y
  // the camera's -y (image v runs down), a half turn about x: q = (0, 1, 0, 0).
  calibration::CameraModel camera;
  camera.width = 640;
  camera.height = 480;
  camera.K = cv::Matx33d(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
  const auto q = tag_orientation(tags.last_corners(), camera);
  ASSERT_TRUE(q);
  EXPECT_NEAR(std::abs((*q)[1]), 1.0, 1e-3);
}

TEST(PlaneProjector, PutsAPixelBackWhereTheRendererSawThePoint) {
  const auto o = camera_test::default_scene();
  PlaneProjector projector(o.camera, mapping_of(o.T_screen_from_camera), o.plane_m);
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{0.01, 0.02}, {0.25, 0.15}, {0.49, 0.29}}) {
    const auto p = projector.camera_point(pixel_of(o, x, y));
    ASSERT_TRUE(p);
    const Eigen::Vector4d s =
        o.T_screen_from_camera * Eigen::Vector4d((*p)[0], (*p)[1], (*p)[2], 1);
    EXPECT_NEAR(s.x(), x, 1e-7);
    EXPECT_NEAR(s.y(), y, 1e-7);
    EXPECT_NEAR(s.z(), o.plane_m, 1e-9);
  }
  EXPECT_NEAR(projector.pixels_for(0.01), 560 * 0.01 / 0.6, 0.5);
}

TEST(FrameStamper, TakesTheDriversClockWhenItIsOursAndCountsTheFramesItDropped) {
  // Buffer stamps (ms, monotonic) 2 ms before each grab, at 60 fps, with frames 3 and 4 lost.
  FrameStamper driver(60.0);
  std::vector<std::uint64_t> numbers;
  std::uint64_t missed = 0;
  for (const int k : {0, 1, 2, 5, 6}) {
    const TimeNs exposure = 5 * kNsPerSecond + k * 16'666'667;
    const auto s = driver.stamp(static_cast<double>(exposure) * 1e-6, exposure + 2'000'000);
    EXPECT_EQ(s.time_ns, exposure);
    numbers.push_back(s.number);
    missed += s.missed;
  }
  EXPECT_EQ(driver.source(), FrameStamp::Driver);
  EXPECT_EQ(numbers, (std::vector<std::uint64_t>{0, 1, 2, 5, 6}));
  EXPECT_EQ(missed, 2u);
  // No stamp, or one on another clock (an hour away): the grab time.
  for (const double ms : {0.0, 3.6e6 + 5000.0}) {
    FrameStamper grab(30.0);
    EXPECT_EQ(grab.stamp(ms, 5 * kNsPerSecond).time_ns, 5 * kNsPerSecond);
    EXPECT_EQ(grab.source(), FrameStamp::Grab);
  }
}

TEST(RawVideo, KeepsItsTableAndSidecarAndRefusesAMalformedRow) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("chaserig_raw_video_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto video = dir / "x_raw.avi";
  {
    RawVideoWriter w(video, {{"URI", "camera:0"}}, {64, 48}, 30, std::nullopt);
    Frame f;
    f.image = cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3));
    for (std::uint64_t n : {0, 1, 3}) {
      f.number = n;
      w.write(f, static_cast<TimeNs>(n) * 33'333'333);
    }
    w.close({{"FramesWritten", 3}});
    EXPECT_THROW(RawVideoWriter(video, {}, {64, 48}, 30, std::nullopt), OutputError);
  }
  ASSERT_TRUE(is_raw_video(video));
  const RawVideo raw = read_raw_video(video);
  EXPECT_EQ(raw.table.numbers, (std::vector<std::uint64_t>{0, 1, 3}));
  EXPECT_EQ(raw.table.times_ns.back(), 99'999'999);
  EXPECT_EQ(raw.sidecar["ChaseRigCameraRaw"]["FramesWritten"], 3);
  // A torn last row (a killed run: no newline yet) is dropped; a bad row is named by its line.
  std::ofstream(frame_table_of(video), std::ios::app) << "4\t1333";
  EXPECT_EQ(read_raw_video(video).table.numbers.size(), 3u);
  std::ofstream(frame_table_of(video)) << "frame\ttime_ns\n0\t0\nx\n1\t5\n";
  try {
    read_raw_video(video);
    FAIL() << "a malformed row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x_raw.tsv:3"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace chaserig::acquisition::camera
