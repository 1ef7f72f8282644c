// camera:N opened through the V4L2 transport, frames converted to grey.
#include "experiments/live_camera_frames.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "acquisition/camera/camera_options.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::experiments {

LiveCameraFrames::LiveCameraFrames(const std::string& uri) : uri_(uri) {
  const std::string scheme = "camera:";
  const auto index = uri.rfind(scheme, 0) == 0
                         ? acquisition::camera::device_index(uri.substr(scheme.size()))
                         : std::nullopt;
  if (!index)
    throw std::invalid_argument("device '" + uri + "': expected camera:N (N = 0, 1, ...)");
  transport_ = acquisition::camera::v4l2_transport(*index, {}, clock_);
  transport_->open(clock_.now());
}

cv::Mat LiveCameraFrames::grab_gray() {
  acquisition::camera::Frame frame;
  const auto st = transport_->read(frame, 5 * acquisition::kNsPerSecond);
  if (st != acquisition::ReadStatus::Ok) {
    throw DeviceError(uri_ + ": the camera delivered no frame" +
                      (st == acquisition::ReadStatus::Error ? " (" + transport_->error() + ")"
                                                            : std::string(" within 5 s")));
  }
  if (frame.image.channels() == 1) return frame.image;
  cv::Mat grey;
  cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace chaserig::experiments
