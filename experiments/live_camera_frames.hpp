// Grey frames from a live camera:N for the calibrate commands' --device mode, through the camera
// driver's V4L2 transport (so a missing, forbidden or busy camera is named as in a run).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "acquisition/camera/frame_transport.hpp"

namespace chaserig::experiments {

class LiveCameraFrames {
 public:
  // Throws std::invalid_argument for a URI that is not camera:N, DeviceError when it cannot open.
  explicit LiveCameraFrames(const std::string& uri);
  // The next frame as 8-bit grey; throws DeviceError when none comes within 5 s.
  cv::Mat grab_gray();

 private:
  std::string uri_;
  acquisition::SteadyClock clock_;
  std::unique_ptr<acquisition::camera::FrameTransport> transport_;
};

}  // namespace chaserig::experiments
