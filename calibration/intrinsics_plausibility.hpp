// Whether fitted intrinsics look like a real lens: distortion at the image corners, a radial
// model that folds back, parameters the views left uncertain, an off-centre principal point.
#pragma once

#include <string>
#include <vector>

#include "calibration/camera_model.hpp"

namespace chaserig::calibration {

// One sentence per doubt, naming the parameter and its value; empty when nothing looks wrong.
// `std_dev` as calibrateCameraExtended gives it (0 where a parameter was held fixed).
std::vector<std::string> implausible_intrinsics(const CameraModel& camera,
                                                const IntrinsicsStd& std_dev);

}  // namespace chaserig::calibration
