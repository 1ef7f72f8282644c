// The stereo driver: triangulation against known geometry, the stereo calibration from board
// corners two cameras see, frames paired by time (a pair whose clocks disagree is an error), and
// a whole `stereo:` session on two rendered videos: 3-D RMS at most 2 mm at 0.6 m.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "acquisition/dataset/file_io.hpp"
#include "acquisition/dataset/session_reader.hpp"
#include "acquisition/stereo/stereo_source.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/stereo_extrinsics.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "rendered_session.hpp"

namespace chaserig::acquisition::stereo {
namespace {

namespace fs = std::filesystem;

using camera_test::camera_at;

StereoRig rig_of(const camera_test::SceneOptions& l, const camera_test::SceneOptions& r) {
  StereoRig rig;
  rig.left = l.camera;
  rig.right = r.camera;
  const Eigen::Matrix4d right_from_left = r.T_screen_from_camera.inverse() * l.T_screen_from_camera;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rig.R(i, j) = right_from_left(i, j);
    rig.T[i] = right_from_left(i, 3);
  }
  return rig;
}

cv::Point2d project(const camera_test::SceneOptions& o, const Eigen::Vector3d& screen) {
  const Eigen::Matrix4d T = o.T_screen_from_camera.inverse();
  const Eigen::Vector3d p = T.topLeftCorner<3, 3>() * screen + T.topRightCorner<3, 1>();
  std::vector<cv::Point2d> out;
  cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(), cv::Vec3d(),
                    o.camera.K, o.camera.dist, out);
  return out[0];
}

TEST(StereoRig, TriangulatesAPointBothCamerasSee) {
  const auto l = camera_at(0.15, -8, -0.2), r = camera_at(0.35, 8, -0.15);
  const StereoRig rig = rig_of(l, r);
  const Eigen::Vector3d truth(0.31, 0.12, 0.05);
  const auto t = triangulate(rig, project(l, truth), project(r, truth));
  ASSERT_TRUE(t);
  const Eigen::Vector4d s =
      l.T_screen_from_camera * Eigen::Vector4d(t->point_m[0], t->point_m[1], t->point_m[2], 1);
  EXPECT_LT((s.head<3>() - truth).norm(), 1e-6);
  EXPECT_LT(t->reprojection_px, 1e-4);
  // A pixel off in one camera shows in the reprojection error.
  const auto off = triangulate(rig, project(l, truth) + cv::Point2d(0, 2.0), project(r, truth));
  ASSERT_TRUE(off);
  EXPECT_GT(off->reprojection_px, 0.5);
  // A file whose R is not a rotation is refused.
  calibration::write_camera("/tmp/chaserig_stereo_rig_camera.json", l.camera);
  StereoRig bad = rig;
  bad.left_json = bad.right_json = read_json_file("/tmp/chaserig_stereo_rig_camera.json");
  auto json = stereo_to_json(bad);
  EXPECT_NO_THROW(stereo_from_json(json, "x.json"));
  json["R"][0][0] = 2.0;
  EXPECT_THROW(stereo_from_json(json, "x.json"), InputError);
}

TEST(StereoCalibration, RecoversTheSecondCamerasPoseFromBoardCorners) {
  const auto l = camera_at(0.15, -8, -0.2), r = camera_at(0.35, 8, -0.15);
  // A 5x7 board of 30 mm tags held in front of the cameras in 6 poses; corners with 0.1 px noise.
  calibration::PatternLayout board;
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 7; ++col) {
      calibration::TagPlacement t;
      t.id = row * 7 + col;
      const double x = 0.04 * col, y = 0.04 * row, s = 0.03;
      t.corners_m = {{{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}}};
      board.tags.push_back(t);
    }
  }
  cv::RNG rng(4);
  std::vector<std::vector<calibration::TagDetection>> left_views, right_views;
  for (int v = 0; v < 6; ++v) {
    const Eigen::Matrix3d tilt =
        (Eigen::AngleAxisd(0.3 * std::sin(v), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(0.3 * std::cos(v * 1.7), Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
    const Eigen::Vector3d origin(0.12 + 0.01 * v, 0.05, 0.15 + 0.02 * v);
    std::vector<calibration::TagDetection> dl, dr;
    for (const auto& t : board.tags) {
      calibration::TagDetection a, b;
      a.id = b.id = t.id;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d p =
            origin + tilt * Eigen::Vector3d(t.corners_m[k][0], t.corners_m[k][1], 0);
        a.corners_px[k] = project(l, p) + cv::Point2d(rng.gaussian(0.1), rng.gaussian(0.1));
        b.corners_px[k] = project(r, p) + cv::Point2d(rng.gaussian(0.1), rng.gaussian(0.1));
      }
      dl.push_back(a);
      dr.push_back(b);
    }
    left_views.push_back(dl);
    right_views.push_back(dr);
  }
  const auto result =
      calibration::calibrate_stereo(board, l.camera, r.camera, left_views, right_views);
  const StereoRig truth = rig_of(l, r);
  EXPECT_LT(cv::norm(result.T - truth.T), 0.5e-3);
  EXPECT_LT(cv::norm(cv::Mat(result.R), cv::Mat(truth.R)), 1e-3);
  EXPECT_LT(result.rms_px, 0.2);
  left_views.resize(2);
  right_views.resize(2);
  EXPECT_THROW(calibration::calibrate_stereo(board, l.camera, r.camera, left_views, right_views),
               std::runtime_error);
}

// Frames at given times, each a grey image, for the pairing logic.
class ScriptedFrames final : public camera::FrameTransport {
 public:
  ScriptedFrames(std::vector<TimeNs> times, cv::Size size)
      : times_(std::move(times)), size_(size) {}
  void open(TimeNs) override {}
  ReadStatus read(camera::Frame& out, TimeNs) override {
    if (next_ >= times_.size()) return ReadStatus::EndOfStream;
    out.image = cv::Mat(size_, CV_8UC3, cv::Scalar(20, 20, 20));
    out.time_ns = out.grab_ns = times_[next_];
    out.number = next_++;
    return ReadStatus::Ok;
  }
  void close() override {}
  std::string error() const override { return {}; }
  bool live() const override { return false; }
  camera::FrameStamp stamp() const override { return camera::FrameStamp::File; }
  cv::Size size() const override { return size_; }
  double nominal_fps() const override { return 60.0; }
  camera::TransportStats stats() const override { return {}; }
  std::string name() const override { return "scripted"; }

 private:
  std::vector<TimeNs> times_;
  cv::Size size_;
  std::size_t next_ = 0;
};

std::vector<TimeNs> every_frame(int n, TimeNs offset) {
  std::vector<TimeNs> t;
  for (int i = 0; i < n; ++i) t.push_back(offset + static_cast<TimeNs>(i) * 16'666'667);
  return t;
}

TEST(StereoSource, PairsFramesByTimeAndRefusesClocksThatDisagree) {
  const auto l = camera_at(0.15, -8, -0.2), r = camera_at(0.35, 8, -0.15);
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  // The right camera starts one frame later and runs 3 ms behind: every left frame but the
  // first has a partner.
  StereoSource pair(
      std::make_unique<ScriptedFrames>(every_frame(20, 0), cv::Size(640, 480)),
      std::make_unique<ScriptedFrames>(every_frame(19, 16'666'667 + 3'000'000), cv::Size(640, 480)),
      rig_of(l, r), {}, {}, "stereo:test", ctx, {});
  pair.start(0);
  Sample s;
  int samples = 0;
  while (pair.read(s, 0) == ReadStatus::Ok) ++samples;
  EXPECT_EQ(pair.read(s, 0), ReadStatus::EndOfStream);
  EXPECT_EQ(samples, 19);
  EXPECT_EQ(pair.session_facts()["UnpairedFrames"], 1);
  // Clocks half a second apart (one camera not on the rig clock) give no pairs: an error that
  // says so.
  StereoSource drifting(
      std::make_unique<ScriptedFrames>(every_frame(200, 0), cv::Size(640, 480)),
      std::make_unique<ScriptedFrames>(every_frame(200, 500'000'000), cv::Size(640, 480)),
      rig_of(l, r), {}, {}, "stereo:test", ctx, {});
  drifting.start(0);
  ReadStatus st = ReadStatus::Ok;
  while ((st = drifting.read(s, 0)) == ReadStatus::Ok) {
  }
  EXPECT_EQ(st, ReadStatus::Error);
  EXPECT_NE(drifting.error().find("frame times disagree"), std::string::npos) << drifting.error();
}

TEST(StereoSession, TriangulatesTheRenderedFingertipWithinTwoMillimetres) {
  const auto r = camera_test::render_stereo_session(
      fs::temp_directory_path() / ("chaserig_stereo_session_" + std::to_string(::getpid())),
      camera_at(0.15, -8, -0.2), camera_at(0.35, 8, -0.15), 8, 6.0);
  experiments::RunRequest req;
  req.device_uri = "stereo:?left=" + r.left_video.string() + "&right=" + r.right_video.string() +
                   "&stereo=" + r.stereo.string();
  req.dataset = r.dir / "runs";
  req.display_file = r.display;
  req.calibration_file = r.calibration;
  const auto result = experiments::run_session(req);
  EXPECT_EQ(result.exit_code, 0) << result.stop_reason;
  const auto rec = read_motion(result.paths.motion_tsv());
  ASSERT_EQ(rec.finger_m.size(), r.truth.size());
  const auto errors = camera_test::track_errors(rec, r.truth, 3);
  EXPECT_GE(errors.valid, r.truth.size() * 99 / 100);
  EXPECT_LE(errors.rms_m, 2e-3);
  ASSERT_TRUE(rec.extra.count("finger_quality"));
  ASSERT_TRUE(fs::exists(result.paths.raw_capture("left.avi")));
  ASSERT_TRUE(fs::exists(result.paths.raw_capture("right.avi")));
  // replay: of either half re-runs the pair through the same tracker: the same files.
  experiments::RunRequest replay;
  replay.device_uri = "replay:" + result.paths.raw_capture("right.avi").string();
  replay.dataset = r.dir / "runs";
  replay.session = "replayed";
  replay.calibration_file = r.calibration;
  const auto again = experiments::run_session(replay);
  EXPECT_FALSE(fs::exists(again.paths.raw_capture("left.avi")));
  EXPECT_EQ(read_text_file(result.paths.motion_tsv()), read_text_file(again.paths.motion_tsv()));
  EXPECT_EQ(read_text_file(result.paths.events_tsv()), read_text_file(again.paths.events_tsv()));
  fs::remove_all(r.dir);
}

}  // namespace
}  // namespace chaserig::acquisition::stereo
