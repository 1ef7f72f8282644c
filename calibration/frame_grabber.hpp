// Live frames from a camera by URI "camera:N" (OpenCV VideoCapture on device N), for the
// calibrate commands' --device mode until acquisition's camera source replaces it.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace cv {
class VideoCapture;
}

namespace chaserig::calibration {

class FrameGrabber {
 public:
  // Throws std::runtime_error naming the URI when it is not camera:N or the camera cannot open.
  explicit FrameGrabber(const std::string& uri);
  ~FrameGrabber();
  FrameGrabber(const FrameGrabber&) = delete;
  FrameGrabber& operator=(const FrameGrabber&) = delete;

  // The next frame as 8-bit grey; throws std::runtime_error when the camera stops delivering.
  cv::Mat grab_gray();
  const std::string& uri() const { return uri_; }

 private:
  std::string uri_;
  std::unique_ptr<cv::VideoCapture> capture_;
};

}  // namespace chaserig::calibration
