// Exact area coverage of each disc by ray casting every supersampled pixel onto its plane, then
// blur and noise; the video through cv::VideoWriter.
#include "camera_scene.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace chaserig::camera_test {

SceneOptions default_scene() {
  SceneOptions o;
  o.camera.width = 640;
  o.camera.height = 480;
  o.camera.K = cv::Matx33d(560, 0, 322.5, 0, 558, 236.0, 0, 0, 1);
  o.camera.dist = cv::Vec<double, 5>(-0.21, 0.06, 0.0008, -0.0005, 0.0);
  // Camera x along screen x, y along -y, z into the screen (-z), tilted 4 degrees about x and
  // 3 about y, 0.6 m before the middle of a 0.5 m x 0.3 m display.
  const double ax = 4.0 * M_PI / 180, ay = 3.0 * M_PI / 180;
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(ax, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(ay, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  o.T_screen_from_camera.topLeftCorner<3, 3>() = tilt * flip;
  o.T_screen_from_camera.topRightCorner<3, 1>() = Eigen::Vector3d(0.25, 0.15, 0.62);
  return o;
}

SceneOptions camera_at(double x_m, double turn_deg, double k1) {
  SceneOptions o = default_scene();
  o.camera.dist[0] = k1;
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  o.T_screen_from_camera.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(turn_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * flip;
  o.T_screen_from_camera.topRightCorner<3, 1>() = Eigen::Vector3d(x_m, 0.15, 0.62);
  return o;
}

SceneRenderer::SceneRenderer(SceneOptions options)
    : options_(std::move(options)),
      rays_(options_.camera, options_.supersample),
      rng_(options_.seed) {
  const auto& cam = options_.camera;
  base_ = cv::Mat(cam.height, cam.width, CV_32FC3, options_.background);
  for (const auto& d : options_.fixed) draw(base_, d);
}

void SceneRenderer::draw(cv::Mat& image, const Disc& disc) const {
  // The pixels near the disc's projection: only those can be covered.
  const double z = disc.z_m.value_or(options_.plane_m);
  const Eigen::Matrix4d T = options_.T_screen_from_camera.inverse();
  const Eigen::Vector3d p =
      T.topLeftCorner<3, 3>() * Eigen::Vector3d(disc.centre_m[0], disc.centre_m[1], z) +
      T.topRightCorner<3, 1>();
  const Eigen::Matrix3d R = options_.T_screen_from_camera.topLeftCorner<3, 3>();
  const Eigen::Vector3d c = options_.T_screen_from_camera.topRightCorner<3, 1>();
  std::vector<cv::Point3d> object{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), options_.camera.K,
                    options_.camera.dist, projected);
  const double radius_px = options_.camera.K(0, 0) * disc.diameter_m / 2 / p.z() * 1.5 + 4;
  const int s = options_.supersample;
  const int x0 = std::max(0, static_cast<int>(projected[0].x - radius_px));
  const int x1 = std::min(image.cols - 1, static_cast<int>(projected[0].x + radius_px));
  const int y0 = std::max(0, static_cast<int>(projected[0].y - radius_px));
  const int y1 = std::min(image.rows - 1, static_cast<int>(projected[0].y + radius_px));
  const double r2 = disc.diameter_m * disc.diameter_m / 4;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      int inside = 0;
      for (int j = 0; j < s; ++j) {
        for (int i = 0; i < s; ++i) {
          // Where this sub-pixel's ray meets the disc's plane.
          const cv::Vec2d ray = rays_.rays().at<cv::Vec2d>(y * s + j, x * s + i);
          const Eigen::Vector3d d = R * Eigen::Vector3d(ray[0], ray[1], 1.0);
          const double t = (z - c.z()) / d.z();
          if (t <= 0) continue;
          const double dx = c.x() + t * d.x() - disc.centre_m[0];
          const double dy = c.y() + t * d.y() - disc.centre_m[1];
          inside += dx * dx + dy * dy <= r2;
        }
      }
      const double a = static_cast<double>(inside) / (s * s);
      auto& px = image.at<cv::Vec3f>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = static_cast<float>((1 - a) * px[k] + a * disc.bgr[k]);
    }
  }
}

cv::Mat SceneRenderer::render(const std::optional<Disc>& marker) {
  cv::Mat image = base_.clone();
  if (marker) draw(image, *marker);
  if (options_.blur_sigma_px > 0) {
    cv::GaussianBlur(image, image, cv::Size(), options_.blur_sigma_px);
  }
  cv::Mat noise(image.size(), CV_32FC3);
  rng_.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
  image += noise;
  cv::Mat out;
  image.convertTo(out, CV_8UC3);
  return out;
}

void write_video(const std::filesystem::path& path, const std::vector<cv::Mat>& frames,
                 double fps) {
  if (frames.empty()) throw std::invalid_argument("write_video: no frames");
  cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                         fps, frames[0].size(), true);
  if (!writer.isOpened()) throw std::runtime_error(path.string() + ": cannot write video");
  for (const auto& f : frames) writer.write(f);
}

}  // namespace chaserig::camera_test
