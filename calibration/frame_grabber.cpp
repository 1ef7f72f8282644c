// Opens camera:N with OpenCV's default backend and converts frames to grey.
#include "calibration/frame_grabber.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace chaserig::calibration {

FrameGrabber::FrameGrabber(const std::string& uri)
    : uri_(uri), capture_(std::make_unique<cv::VideoCapture>()) {
  const std::string scheme = "camera:";
  int index = -1;
  size_t used = 0;
  if (uri.rfind(scheme, 0) == 0 && uri.size() > scheme.size()) {
    try {
      index = std::stoi(uri.substr(scheme.size()), &used);
    } catch (const std::exception&) {
      index = -1;
    }
  }
  if (index < 0 || used != uri.size() - scheme.size()) {
    throw std::runtime_error("device '" + uri + "': expected camera:N (N = 0, 1, ...)");
  }
  // OpenCV logs each backend it tries; our one error below says what matters.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  if (!capture_->open(index)) {
    throw std::runtime_error("device '" + uri + "': cannot open camera " + std::to_string(index) +
                             " (no /dev/video" + std::to_string(index) + "?)");
  }
}

FrameGrabber::~FrameGrabber() = default;

cv::Mat FrameGrabber::grab_gray() {
  cv::Mat frame;
  if (!capture_->read(frame) || frame.empty()) {
    throw std::runtime_error("device '" + uri_ + "': the camera delivered no frame");
  }
  if (frame.channels() == 1) return frame;
  cv::Mat gray;
  cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace chaserig::calibration
