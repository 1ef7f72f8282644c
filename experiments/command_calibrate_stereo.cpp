// `chaserig calibrate stereo`: where the second camera of a stereo pair sits relative to the
// first, from simultaneous photos of the printed board, each camera calibrated first; writes the
// STEREO_JSON that `stereo:` reads.
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>

#include "acquisition/stereo/stereo_rig.hpp"
#include "calibration/layout_json.hpp"
#include "calibration/stereo_extrinsics.hpp"
#include "calibration/tag_detector.hpp"
#include "experiments/commands.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {
namespace {
namespace cal = chaserig::calibration;

struct StereoOptions {
  std::string board, left_camera, right_camera, out;
  std::vector<std::string> left_images, right_images;
  double max_rms_px = 1.0;
};

std::vector<std::vector<cal::TagDetection>> detect_all(const std::vector<std::string>& images,
                                                       const cal::CameraModel& camera,
                                                       const std::string& family) {
  cal::DetectorOptions d;
  d.family = family;
  d.decimate = 1.0;  // calibration detects at full resolution (see README, Calibration)
  const cal::TagDetector detector(d);
  std::vector<std::vector<cal::TagDetection>> views;
  for (const auto& path : images) {
    const cv::Mat image = cal::read_gray_image(path);
    if (image.cols != camera.width || image.rows != camera.height) {
      throw CommandFailed(path + ": " + std::to_string(image.cols) + "x" +
                              std::to_string(image.rows) + " but its camera was calibrated at " +
                              std::to_string(camera.width) + "x" + std::to_string(camera.height),
                          kExitInput);
    }
    views.push_back(detector.detect(image));
  }
  return views;
}

void run_stereo(const StereoOptions& o) {
  if (o.left_images.size() != o.right_images.size()) {
    throw CommandFailed("give as many --left-images as --right-images (" +
                            std::to_string(o.left_images.size()) + " and " +
                            std::to_string(o.right_images.size()) + "): they are taken in pairs",
                        kExitUsage);
  }
  const cal::PatternLayout board = cal::read_layout(o.board);
  acquisition::stereo::StereoRig rig;
  rig.left_json = read_json_file(o.left_camera);
  rig.right_json = read_json_file(o.right_camera);
  rig.left = cal::camera_from_json(rig.left_json, o.left_camera);
  rig.right = cal::camera_from_json(rig.right_json, o.right_camera);
  const auto result = cal::calibrate_stereo(board, rig.left, rig.right,
                                            detect_all(o.left_images, rig.left, board.family),
                                            detect_all(o.right_images, rig.right, board.family));
  rig.R = result.R;
  rig.T = result.T;
  rig.rms_px = result.rms_px;
  std::cout << std::fixed << std::setprecision(4);
  for (const int i : result.pairs_skipped) {
    std::cout << "pair " << i + 1 << ": skipped (fewer than 4 board tags seen by both)\n";
  }
  std::cout << "baseline " << cv::norm(rig.T) << " m, T " << rig.T[0] << " " << rig.T[1] << " "
            << rig.T[2] << " m; rms " << rig.rms_px << " px over " << result.pairs_used.size()
            << " pairs\n";
  if (rig.rms_px > o.max_rms_px) {
    throw CommandFailed("stereo calibration refused: rms " + std::to_string(rig.rms_px) +
                            " px is over --max-rms-px " + std::to_string(o.max_rms_px),
                        kExitFailure);
  }
  acquisition::stereo::write_stereo(o.out, rig);
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void add_calibrate_stereo_command(CLI::App* calibrate) {
  auto o = std::make_shared<StereoOptions>();
  auto* cmd = calibrate->add_subcommand(
      "stereo", "A second camera's pose relative to the first, from pairs of board photos");
  cmd->add_option("--board", o->board, "BOARD.json of the printed board")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--left-camera", o->left_camera, "CAMERA_JSON of the first camera")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--right-camera", o->right_camera, "CAMERA_JSON of the second camera")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--left-images", o->left_images, "The first camera's photos, in order")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--right-images", o->right_images, "The second camera's, taken at the same times")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-rms-px", o->max_rms_px, "Refuse over this reprojection rms")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "STEREO_JSON to write")->required();
  cmd->callback([o] { run_stereo(*o); });
}

}  // namespace chaserig::experiments
