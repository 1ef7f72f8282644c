// The limits are judged at the image corner, the farthest any detected point can be, because a
// coefficient's size alone says little: k3 = -5 is harmless on a telephoto lens's small radii.
#include "calibration/intrinsics_plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace chaserig::calibration {
namespace {

// Beyond what an ordinary (non-fisheye) webcam or machine-vision lens shows at its corners.
constexpr double kMaxCornerShift = 0.25;  // radial distortion, fraction of the corner's radius
constexpr double kMaxTerm = 0.5;          // one coefficient's own share before others cancel it
// Uncertainty that matters: a few pixels at the corners, 1 % of a focal length.
constexpr double kMaxCornerShiftStd = 0.02;
constexpr double kMaxFocalStd = 0.01;
constexpr double kMaxCentreStd = 0.02;     // of the image size
constexpr double kMaxCentreOffset = 0.10;  // principal point from the image centre, of its size
constexpr double kMaxAspect = 0.05;        // |fx / fy - 1|

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// Largest normalised radius (x/z, y/z before distortion, approximately) of an image corner.
double corner_radius(const CameraModel& c) {
  double r = 0.0;
  for (const double u : {0.0, c.width - 1.0}) {
    for (const double v : {0.0, c.height - 1.0}) {
      r = std::max(r, std::hypot((u - c.K(0, 2)) / c.K(0, 0), (v - c.K(1, 2)) / c.K(1, 1)));
    }
  }
  return r;
}

double radial(const CameraModel& c, double r) {
  const double r2 = r * r;
  return r2 * (c.dist[0] + r2 * (c.dist[1] + r2 * c.dist[4]));
}

}  // namespace

std::vector<std::string> implausible_intrinsics(const CameraModel& c,
                                                const IntrinsicsStd& std_dev) {
  std::vector<std::string> out;
  const double rc = corner_radius(c);
  const double shift = radial(c, rc);
  const double terms[3] = {c.dist[0] * std::pow(rc, 2), c.dist[1] * std::pow(rc, 4),
                           c.dist[4] * std::pow(rc, 6)};
  const char* const names[3] = {"k1", "k2", "k3"};
  std::string coefficients = "k1 ";
  coefficients += fixed(c.dist[0], 3);
  coefficients += ", k2 ";
  coefficients += fixed(c.dist[1], 3);
  coefficients += ", k3 ";
  coefficients += fixed(c.dist[4], 3);
  if (std::abs(shift) > kMaxCornerShift) {
    std::string w = "radial distortion moves the image corners by ";
    w += fixed(100 * shift, 0);
    w += " % of their distance from the centre (";
    w += coefficients;
    w += "): implausible for a non-fisheye lens; add views with the board in the corners";
    out.push_back(w);
  } else {
    for (int i = 0; i < 3; ++i) {
      if (std::abs(terms[i]) <= kMaxTerm) continue;
      std::string w = names[i];
      w += " alone would move the image corners by ";
      w += fixed(100 * terms[i], 0);
      w += " % and the other terms cancel it (";
      w += coefficients;
      w += "): the views do not pin the distortion down";
      out.push_back(w);
      break;
    }
  }
  // r (1 + radial(r)) must grow with r, or two rays land on one pixel inside the image.
  for (int i = 1; i <= 100; ++i) {
    const double r0 = rc * (i - 1) / 100, r1 = rc * i / 100;
    if (r1 * (1 + radial(c, r1)) <= r0 * (1 + radial(c, r0))) {
      std::string w = "the radial distortion folds back at ";
      w += std::to_string(i);
      w += " % of the way to the image corner (";
      w += coefficients;
      w += "): the fit follows noise there";
      out.push_back(w);
      break;
    }
  }

  const char* const all[9] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  const double value[9] = {c.K(0, 0), c.K(1, 1), c.K(0, 2), c.K(1, 2), c.dist[0],
                           c.dist[1], c.dist[2], c.dist[3], c.dist[4]};
  // What one standard deviation of each parameter means: a fraction of the focal length, of the
  // image size, or of the corner's radius it moves the corners by.
  const double effect[9] = {
      std_dev[0] / c.K(0, 0), std_dev[1] / c.K(1, 1),       std_dev[2] / c.width,
      std_dev[3] / c.height,  std_dev[4] * std::pow(rc, 2), std_dev[5] * std::pow(rc, 4),
      3 * std_dev[6] * rc,    3 * std_dev[7] * rc,          std_dev[8] * std::pow(rc, 6)};
  for (int i = 0; i < 9; ++i) {
    const double limit = i < 2 ? kMaxFocalStd : i < 4 ? kMaxCentreStd : kMaxCornerShiftStd;
    if (!(effect[i] <= limit)) {
      std::string w = all[i];
      w += " = ";
      w += fixed(value[i], i < 4 ? 1 : 3);
      w += " +- ";
      w += fixed(std_dev[static_cast<size_t>(i)], i < 4 ? 1 : 3);
      w += i < 4 ? " px" : "";
      w += " (1 standard deviation): the views leave it uncertain; add views from more angles";
      out.push_back(w);
    }
  }

  const double du = (c.K(0, 2) - (c.width - 1) / 2.0) / c.width;
  const double dv = (c.K(1, 2) - (c.height - 1) / 2.0) / c.height;
  if (std::abs(du) > kMaxCentreOffset || std::abs(dv) > kMaxCentreOffset) {
    std::string w = "the principal point (";
    w += fixed(c.K(0, 2), 1);
    w += ", ";
    w += fixed(c.K(1, 2), 1);
    w += ") px is ";
    w += fixed(100 * du, 0);
    w += " % of the width and ";
    w += fixed(100 * dv, 0);
    w += " % of the height from the image centre: unusual unless the image was cropped";
    out.push_back(w);
  }
  if (std::abs(c.K(0, 0) / c.K(1, 1) - 1) > kMaxAspect) {
    std::string w = "fx ";
    w += fixed(c.K(0, 0), 1);
    w += " and fy ";
    w += fixed(c.K(1, 1), 1);
    w += " px differ by more than 5 %: pixels are almost always square";
    out.push_back(w);
  }
  return out;
}

}  // namespace chaserig::calibration
