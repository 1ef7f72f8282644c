// Ray casting from each supersampled pixel to the pattern plane, bilinear texture lookup, box
// downsampling, Gaussian blur and Gaussian noise.
#include "synthetic_camera.hpp"

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace chaserig::calibration::synthetic {

RayGrid::RayGrid(const CameraModel& camera, int supersample)
    : camera_(camera), supersample_(supersample) {
  const int w = camera.width * supersample;
  const int h = camera.height * supersample;
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<size_t>(w) * static_cast<size_t>(h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      pixels.emplace_back((x + 0.5) / supersample - 0.5, (y + 0.5) / supersample - 0.5);
    }
  }
  // A fixed 20 iterations (no per-point error check) converge to 1e-9 for these distortions and
  // are several times faster than undistort_normalized's criteria over millions of points.
  std::vector<cv::Point2d> rays;
  cv::undistortPoints(pixels, rays, camera.K, camera.dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT, 20, 0.0));
  rays_ = cv::Mat(h, w, CV_64FC2);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto& r =
          rays[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
      rays_.at<cv::Vec2d>(y, x) = {r.x, r.y};
    }
  }
}

cv::Mat render_view(const RayGrid& grid, const PatternLayout& layout, const cv::Mat& texture,
                    const Eigen::Matrix4d& T_camera_from_pattern, const RenderOptions& options) {
  const Eigen::Matrix4d T = T_camera_from_pattern.inverse();
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d o = T.topRightCorner<3, 1>();
  cv::Mat map_x(grid.rays().size(), CV_32FC1);
  cv::Mat map_y(grid.rays().size(), CV_32FC1);
  for (int y = 0; y < grid.rays().rows; ++y) {
    for (int x = 0; x < grid.rays().cols; ++x) {
      const cv::Vec2d r = grid.rays().at<cv::Vec2d>(y, x);
      const Eigen::Vector3d d = R * Eigen::Vector3d(r[0], r[1], 1.0);
      const double s = -o.z() / d.z();
      Point2 px{-1e6, -1e6};
      if (s > 0) px = layout.display.px_from_m(o.x() + s * d.x(), o.y() + s * d.y());
      // remap samples texel centres at integers (OpenCV); the layout's pixels are continuous.
      map_x.at<float>(y, x) = static_cast<float>(px[0] - 0.5);
      map_y.at<float>(y, x) = static_cast<float>(px[1] - 0.5);
    }
  }
  cv::Mat big;
  cv::Mat texture_f;
  texture.convertTo(texture_f, CV_32F);
  cv::remap(texture_f, big, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(options.background));
  cv::Mat image;
  cv::resize(big, image, cv::Size(grid.camera().width, grid.camera().height), 0, 0, cv::INTER_AREA);
  if (options.blur_sigma_px > 0) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_sigma_px);
  }
  cv::Mat noise(image.size(), CV_32F);
  cv::RNG rng(options.seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noise_sigma);
  image += noise;
  cv::Mat out;
  image.convertTo(out, CV_8U);
  return out;
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& position_m, const Eigen::Vector3d& target_m) {
  const Eigen::Vector3d z = (target_m - position_m).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(0, -1, 0).cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = x;
  T.block<3, 1>(0, 1) = y;
  T.block<3, 1>(0, 2) = z;
  T.block<3, 1>(0, 3) = position_m;
  return T;
}

}  // namespace chaserig::calibration::synthetic
