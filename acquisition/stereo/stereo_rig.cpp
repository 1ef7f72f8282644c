// STEREO_JSON reading and writing, and DLT triangulation with its reprojection error.
#include "acquisition/stereo/stereo_rig.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition::stereo {
namespace jf = chaserig::json;

StereoRig stereo_from_json(const nlohmann::json& json, const std::string& where) {
  StereoRig rig;
  jf::object(json, where);
  rig.left_json = jf::member(json, "left", where);
  rig.right_json = jf::member(json, "right", where);
  rig.left = calibration::camera_from_json(rig.left_json, where + ": left");
  rig.right = calibration::camera_from_json(rig.right_json, where + ": right");
  const auto& R = jf::array(jf::member(json, "R", where), 3, where + ": R");
  for (int r = 0; r < 3; ++r) {
    const std::string at = where + ": R[" + std::to_string(r) + "]";
    jf::array(R[r], 3, at);
    for (int c = 0; c < 3; ++c) rig.R(r, c) = jf::number(R[r][c], at);
  }
  // A rotation: R^T R = I and det R = 1, to the precision a file keeps.
  const cv::Matx33d I = rig.R.t() * rig.R;
  if (cv::norm(I - cv::Matx33d::eye()) > 1e-6 || cv::determinant(rig.R) < 0) {
    throw InputError(where + ": R is not a rotation");
  }
  const auto& T = jf::array(jf::member(json, "T", where), 3, where + ": T");
  for (int i = 0; i < 3; ++i) rig.T[i] = jf::number(T[i], where + ": T");
  if (cv::norm(rig.T) < 1e-3 || cv::norm(rig.T) > 10) {
    throw InputError(where + ": T (the baseline) must be 1 mm to 10 m, in metres");
  }
  rig.rms_px = json.contains("rms_px") ? jf::number(json["rms_px"], where + ": rms_px") : 0.0;
  return rig;
}

StereoRig read_stereo(const std::string& path) {
  return stereo_from_json(read_json_file(path), path);
}

nlohmann::json stereo_to_json(const StereoRig& rig) {
  nlohmann::json R = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) R.push_back({rig.R(r, 0), rig.R(r, 1), rig.R(r, 2)});
  return {{"left", rig.left_json},
          {"right", rig.right_json},
          {"R", R},
          {"T", {rig.T[0], rig.T[1], rig.T[2]}},
          {"rms_px", rig.rms_px}};
}

void write_stereo(const std::string& path, const StereoRig& rig) {
  write_json_atomically(path, stereo_to_json(rig));
}

std::optional<Triangulated> triangulate(const StereoRig& rig, cv::Point2d left_px,
                                        cv::Point2d right_px) {
  const auto l = calibration::undistort_normalized(rig.left, {left_px});
  const auto r = calibration::undistort_normalized(rig.right, {right_px});
  // DLT in normalised coordinates: P_left = [I | 0], P_right = [R | T].
  cv::Matx44d A;
  const cv::Matx34d P1(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0);
  const cv::Matx34d P2(rig.R(0, 0), rig.R(0, 1), rig.R(0, 2), rig.T[0], rig.R(1, 0), rig.R(1, 1),
                       rig.R(1, 2), rig.T[1], rig.R(2, 0), rig.R(2, 1), rig.R(2, 2), rig.T[2]);
  for (int c = 0; c < 4; ++c) {
    A(0, c) = l[0].x * P1(2, c) - P1(0, c);
    A(1, c) = l[0].y * P1(2, c) - P1(1, c);
    A(2, c) = r[0].x * P2(2, c) - P2(0, c);
    A(3, c) = r[0].y * P2(2, c) - P2(1, c);
  }
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(A), w, u, vt, cv::SVD::FULL_UV);
  const double h = vt.at<double>(3, 3);
  if (std::abs(h) < 1e-15) return std::nullopt;
  const cv::Vec3d X(vt.at<double>(3, 0) / h, vt.at<double>(3, 1) / h, vt.at<double>(3, 2) / h);
  const cv::Vec3d Xr = rig.R * X + rig.T;
  if (X[2] <= 0 || Xr[2] <= 0) return std::nullopt;
  std::vector<cv::Point2d> pl, pr;
  cv::projectPoints(std::vector<cv::Point3d>{{X[0], X[1], X[2]}}, cv::Vec3d(), cv::Vec3d(),
                    rig.left.K, rig.left.dist, pl);
  cv::projectPoints(std::vector<cv::Point3d>{{Xr[0], Xr[1], Xr[2]}}, cv::Vec3d(), cv::Vec3d(),
                    rig.right.K, rig.right.dist, pr);
  const double el = std::hypot(pl[0].x - left_px.x, pl[0].y - left_px.y);
  const double er = std::hypot(pr[0].x - right_px.x, pr[0].y - right_px.y);
  return Triangulated{{X[0], X[1], X[2]}, std::sqrt((el * el + er * er) / 2)};
}

}  // namespace chaserig::acquisition::stereo
