// `chaserig calibrate camera|screen|points|check`: camera intrinsics from a printed board, the
// camera's pose to the screen from on-screen tags, point registration, and checking a file.
#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "acquisition/clock.hpp"
#include "acquisition/interrupt.hpp"
#include "acquisition/pipeline/pipeline.hpp"
#include "acquisition/registry.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/camera_intrinsics.hpp"
#include "calibration/camera_model.hpp"
#include "calibration/layout_json.hpp"
#include "calibration/point_registration.hpp"
#include "calibration/point_table.hpp"
#include "calibration/point_targets.hpp"
#include "calibration/screen_pose.hpp"
#include "calibration/tag_detector.hpp"
#include "calibration/tag_id_ranges.hpp"
#include "experiments/commands.hpp"
#include "experiments/live_camera_frames.hpp"
#include "experiments/point_capture.hpp"
#include "experiments/presenter_choice.hpp"
#include "experiments/run_seed.hpp"
#include "stimulus/window_display.hpp"

namespace chaserig::experiments {
namespace {
namespace cal = chaserig::calibration;
namespace acq = chaserig::acquisition;
namespace fs = std::filesystem;

// Detector settings shared by the camera and screen commands. Full resolution by default:
// decimation biases the corners of small tags by up to 0.05 px (tests/calibration).
struct DetectOptions {
  double decimate = 1.0;
  int threads = 1;
};

void add_detect_options(CLI::App* cmd, DetectOptions& d) {
  cmd->add_option("--decimate", d.decimate, "Quad search decimation (1 = full resolution)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 8.0));
  cmd->add_option("--threads", d.threads, "Detector threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
}

cal::TagDetector make_detector(const DetectOptions& d, const std::string& family) {
  cal::DetectorOptions options;
  options.family = family;
  options.decimate = d.decimate;
  options.threads = d.threads;
  return cal::TagDetector(options);
}

// Exactly one of a file source (--images, --points) and --device.
void require_one_source(bool files, bool device, const std::string& files_option = "--images") {
  if (files == device) {
    throw CommandFailed("give exactly one of " + files_option + " and --device", kExitUsage);
  }
}

template <typename Write>
void write_output(const std::string& path, Write write) {
  try {
    write();
  } catch (const std::runtime_error& e) {
    throw CommandFailed(e.what(), kExitOutput);
  }
  std::cout << "wrote " << path << "\n";
}

std::vector<std::string> images_in(const std::string& dir) {
  static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".bmp",
                                                    ".pgm", ".tif", ".tiff"};
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (entry.is_regular_file() && kExtensions.count(ext)) out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw CommandFailed(dir + ": no images (png, jpg, bmp, pgm, tif)", kExitInput);
  return out;
}

// ---- calibrate camera ----

struct CameraOptions {
  std::string board;
  std::string images;
  std::string device;
  std::string out;
  int views = 20;
  double interval_s = 1.0;
  double max_view_rms_px = 1.0;
  bool fit_k3 = false;
  DetectOptions detect;
};

void run_camera(const CameraOptions& o) {
  require_one_source(!o.images.empty(), !o.device.empty());
  const cal::PatternLayout board = cal::read_layout(o.board);
  const cal::TagDetector detector = make_detector(o.detect, board.family);
  std::vector<std::vector<cal::TagDetection>> views;
  std::vector<std::string> names;
  cv::Size size;
  if (!o.images.empty()) {
    for (const auto& path : images_in(o.images)) {
      const cv::Mat image = cal::read_gray_image(path);
      if (views.empty()) size = image.size();
      if (image.size() != size) {
        throw CommandFailed(path + ": " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + " differs from the first image's " +
                                std::to_string(size.width) + "x" + std::to_string(size.height),
                            kExitInput);
      }
      views.push_back(detector.detect(image));
      names.push_back(fs::path(path).filename().string());
    }
  } else {
    // Live: keep a frame showing enough board tags every interval_s while the operator moves it.
    LiveCameraFrames grabber(o.device);
    auto last = std::chrono::steady_clock::now() - std::chrono::hours(1);
    for (int frames = 0; static_cast<int>(views.size()) < o.views; ++frames) {
      if (frames > 100 * o.views) {
        throw CommandFailed(o.device + ": the board was seen in only " +
                                std::to_string(views.size()) + " of " + std::to_string(frames) +
                                " frames",
                            kExitDevice);
      }
      const cv::Mat image = grabber.grab_gray();
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() < o.interval_s) continue;
      auto detections = detector.detect(image);
      if (detections.size() < 4) continue;
      last = now;
      size = image.size();
      views.push_back(std::move(detections));
      names.push_back("frame " + std::to_string(views.size()));
      std::cerr << "view " << views.size() << "/" << o.views << ": " << views.back().size()
                << " tags\n";
    }
  }
  cal::IntrinsicsOptions options;
  options.max_view_rms_px = o.max_view_rms_px;
  options.fix_k3 = !o.fit_k3;
  const auto result = cal::calibrate_intrinsics(board, views, size, options);
  std::cout << std::fixed << std::setprecision(3);
  for (size_t i = 0; i < result.view_index.size(); ++i) {
    const auto at = static_cast<size_t>(result.view_index[i]);
    std::cout << "view " << names[at] << ": " << views[at].size() << " tags, rms "
              << result.view_rms_px[i] << " px\n";
  }
  for (int i : result.dropped_views)
    std::cout << "view " << names[static_cast<size_t>(i)] << ": dropped (outlier)\n";
  for (int i : result.skipped_views) {
    std::cout << "view " << names[static_cast<size_t>(i)] << ": skipped (fewer than "
              << options.min_tags_per_view << " board tags)\n";
  }
  const auto& c = result.camera;
  std::cout << "fx " << c.K(0, 0) << " fy " << c.K(1, 1) << " cx " << c.K(0, 2) << " cy "
            << c.K(1, 2) << " px; dist " << c.dist[0] << " " << c.dist[1] << " " << c.dist[2] << " "
            << c.dist[3] << " " << c.dist[4] << "\n"
            << "rms " << c.rms_px << " px over " << result.view_index.size() << " views\n";
  const cal::CameraFitReport& report = result.report;
  std::cout << "std dev";
  for (size_t i = 0; i < report.std_dev.size(); ++i) {
    std::cout << " " << cal::kIntrinsicNames[i] << " " << report.std_dev[i];
  }
  std::cout << (report.k3_fixed ? " (k3 fixed at 0; --k3 fits it)" : "") << "\n"
            << "corners per image cell (3 x 3, from the top-left):";
  for (int n : report.coverage.corners) std::cout << " " << n;
  std::cout << "\n";
  for (const auto& w : report.warnings) std::cerr << "warning: " << w << "\n";
  write_output(o.out, [&] { cal::write_camera(o.out, c, &report); });
}

// ---- calibrate screen ----

struct ScreenOptions {
  std::string camera;
  std::string layout;
  std::vector<std::string> images;
  std::string device;
  int frames = 10;
  std::string out;
  double max_rms_mm = 5.0;
  DetectOptions detect;
};

// A printed board left in view is no reason to refuse the screen: its ids are never the
// pattern's, so they are set aside (any other unknown id is still an error, in screen_pose).
void ignore_board_tags(const cal::PatternLayout& layout,
                       std::vector<std::vector<cal::TagDetection>>& views) {
  std::set<int> ignored;
  for (auto& view : views) {
    const auto board = [&](const cal::TagDetection& det) {
      return layout.find(det.id) == nullptr && cal::is_board_id(layout.family, det.id);
    };
    for (const auto& det : view)
      if (board(det)) ignored.insert(det.id);
    view.erase(std::remove_if(view.begin(), view.end(), board), view.end());
  }
  if (ignored.empty()) return;
  std::cerr << "ignored tags";
  for (int id : ignored) std::cerr << " " << id;
  std::cerr << ": ids from " << cal::kBoardFirstId
            << " on are a printed board's, not the pattern's\n";
}

void run_screen(const ScreenOptions& o) {
  require_one_source(!o.images.empty(), !o.device.empty());
  const cal::CameraModel camera = cal::read_camera(o.camera);
  const cal::PatternLayout layout = cal::read_layout(o.layout);
  const cal::TagDetector detector = make_detector(o.detect, layout.family);
  std::vector<cv::Mat> images;
  std::vector<std::string> names;
  if (!o.images.empty()) {
    for (const auto& path : o.images) {
      images.push_back(cal::read_gray_image(path));
      names.push_back(path);
    }
  } else {
    LiveCameraFrames grabber(o.device);
    for (int i = 0; i < o.frames; ++i) {
      images.push_back(grabber.grab_gray());
      names.push_back(o.device + " frame " + std::to_string(i + 1));
    }
  }
  std::vector<std::vector<cal::TagDetection>> views;
  for (size_t i = 0; i < images.size(); ++i) {
    if (images[i].cols != camera.width || images[i].rows != camera.height) {
      throw CommandFailed(names[i] + ": " + std::to_string(images[i].cols) + "x" +
                              std::to_string(images[i].rows) + " but " + o.camera + " is " +
                              std::to_string(camera.width) + "x" + std::to_string(camera.height),
                          kExitInput);
    }
    views.push_back(detector.detect(images[i]));
    if (views.back().empty()) std::cerr << names[i] << ": no tags found\n";
  }
  ignore_board_tags(layout, views);
  cal::ScreenPose pose;
  try {
    pose = cal::estimate_screen_pose(camera, layout, views);
  } catch (const std::runtime_error& e) {
    throw CommandFailed(e.what(), kExitFailure);
  }
  const double worst = *std::max_element(pose.residuals_mm.begin(), pose.residuals_mm.end());
  std::cout << std::fixed << std::setprecision(3) << "screen pose: " << pose.corners_used / 4
            << " tag detections in " << views.size() << " images, camera " << pose.distance_m
            << " m from the screen plane\n"
            << "residuals on the screen plane: rms " << pose.rms_mm << " mm, max " << worst
            << " mm over " << pose.corners_used << " corners\n";
  for (int id : pose.dropped_tag_ids) std::cout << "tag " << id << ": dropped (outlier)\n";
  if (pose.rms_mm > o.max_rms_mm) {
    throw CommandFailed("screen pose refused: rms " + std::to_string(pose.rms_mm) +
                            " mm is over --max-rms-mm " + std::to_string(o.max_rms_mm),
                        kExitFailure);
  }
  cal::CalibrationFile file;
  file.kind = "screen";
  file.T_screen_from_capture = pose.T_screen_from_camera;
  file.rms_mm = pose.rms_mm;
  file.residuals_mm = pose.residuals_mm;
  file.created = cal::utc_now_iso8601();
  if (!o.device.empty()) {
    file.device = o.device;
  } else {
    for (const auto& path : o.images) file.device += (file.device.empty() ? "" : " ") + path;
  }
  write_output(o.out, [&] { cal::write_calibration(o.out, file); });
}

// ---- calibrate points ----

struct PointsOptions {
  std::string points;
  std::string device;
  std::string out;
  std::string save_points;
  std::string display;
  bool with_scale = false;
  int targets = 9;
  double margin_mm = 50.0;
  std::optional<std::uint64_t> seed;  // unset: a fresh one (reported)
  PresenterOptions presenter;
  PointCaptureOptions capture;
  cal::RegistrationOptions registration;
};

// The live half of `calibrate points`: show the targets, capture a still point on each.
std::vector<cal::PointPair> capture_live(const PointsOptions& o) {
  const acq::ResolvedDevice device = acq::resolve_device(o.device);
  std::optional<cal::DisplayGeometry> file_display;
  if (!o.display.empty()) file_display = cal::load_display(o.display);
  auto window = open_window(o.presenter.choice(), o.presenter.monitor_index(), file_display);
  const cal::DisplayGeometry display =
      window ? stimulus::window_display(*window, file_display, o.display)
             : file_display.value_or(cal::DisplayGeometry{});
  if (window) {
    stimulus::print_display_size(
        display, stimulus::window_display_size(*window, file_display, o.display), std::cerr);
  }
  const auto targets = cal::point_targets(display, o.targets, o.margin_mm * 1e-3);

  const std::unique_ptr<acq::Clock> clock =
      acq::make_run_clock(window != nullptr || device.paced_by_world());
  std::unique_ptr<PointScreen> screen;
  if (window) {
    screen = std::make_unique<WindowPointScreen>(std::move(window), display, *clock);
  } else {
    screen = std::make_unique<HeadlessPointScreen>(*clock);
  }
  acq::SourceContext ctx;
  ctx.clock = clock.get();
  ctx.targets = screen.get();
  const auto centre = display.centre_m();
  ctx.rest_position_m = {centre[0], centre[1], 0.0};
  ctx.seed = seed_or_fresh(o.seed);
  acq::InterruptScope interrupt_scope;  // Ctrl-C cancels, at any target or device start-up
  std::unique_ptr<acq::Source> source = device.open(ctx);
  acq::PipelineOptions pipeline_options;
  pipeline_options.threaded = !clock->is_manual();
  acq::Pipeline pipeline(*source, *clock, pipeline_options);
  try {
    pipeline.start();
  } catch (const std::runtime_error& e) {
    throw CommandFailed(e.what(), kExitDevice);
  }
  std::cerr << "point calibration with " << o.device << ": " << targets.size()
            << " targets; hold the fingertip still on each until it is captured"
            << (screen->paces_loop() ? " (Space skips a target, Esc cancels)" : "") << "\n";
  print_seed(ctx.seed, o.seed.has_value(), std::cerr);
  const PointCapture capture =
      capture_points(pipeline, *clock, *screen, targets, o.capture, std::cerr);
  pipeline.stop();
  if (capture.cancelled) {
    throw CommandFailed(std::string("point calibration ") +
                            (acq::interrupt_requested() ? "interrupted by signal" : "cancelled") +
                            "; nothing written",
                        kExitFailure);
  }
  if (capture.faults.any()) std::cerr << "device faults: " << capture.faults.to_json() << "\n";
  if (capture.pairs.size() < 3) {
    throw CommandFailed("point calibration: only " + std::to_string(capture.pairs.size()) + " of " +
                            std::to_string(targets.size()) +
                            " targets captured; 3 or more are needed",
                        kExitFailure);
  }
  return capture.pairs;
}

void run_points(const PointsOptions& o) {
  require_one_source(!o.points.empty(), !o.device.empty(), "--points");
  const auto pairs = o.points.empty() ? capture_live(o) : cal::read_point_table(o.points);
  const std::string source = o.points.empty() ? o.device : o.points;
  if (!o.save_points.empty()) {
    write_output(o.save_points, [&] { cal::write_point_table(o.save_points, pairs); });
  }
  cal::RegistrationOptions options = o.registration;
  options.with_scale = o.with_scale;
  cal::Registration reg;
  try {
    reg = cal::register_points(pairs, options);
  } catch (const std::invalid_argument& e) {
    throw CommandFailed(source + ": " + e.what(), kExitFailure);
  }
  std::cout << std::fixed << std::setprecision(3);
  for (size_t i = 0; i < pairs.size(); ++i) {
    std::cout << "point " << i + 1 << ": " << reg.residuals_mm[i] << " mm"
              << (reg.inlier[i] ? "" : "  outlier") << "\n";
  }
  std::cout << "rms " << reg.rms_mm << " mm over " << reg.inlier_count << " of " << pairs.size()
            << " points; scale " << std::setprecision(6) << reg.scale << "\n";
  if (!reg.accepted)
    throw CommandFailed("point registration refused: " + reg.refusal, kExitFailure);
  cal::CalibrationFile file;
  file.kind = "points";
  file.T_screen_from_capture = reg.T_screen_from_capture;
  file.rms_mm = reg.rms_mm;
  file.residuals_mm = reg.residuals_mm;
  file.created = cal::utc_now_iso8601();
  file.device = source;
  write_output(o.out, [&] { cal::write_calibration(o.out, file); });
}

// ---- calibrate check ----

void run_check(const std::string& path, double max_rms_mm, double max_point_mm) {
  const cal::CalibrationFile file = cal::read_calibration(path);
  const Eigen::Matrix4d& T = file.T_screen_from_capture;
  const double scale = cal::transform_scale(T);
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(T.topLeftCorner<3, 3>() / scale));
  const auto worst_it = std::max_element(file.residuals_mm.begin(), file.residuals_mm.end());
  const double worst = worst_it == file.residuals_mm.end() ? 0.0 : *worst_it;
  const auto worst_point = worst_it - file.residuals_mm.begin() + 1;  // counted from 1
  std::cout << std::fixed << std::setprecision(3) << path << ": valid calibration (version "
            << file.version << ", kind " << file.kind << ")\n"
            << "created " << file.created << " from " << file.device << "\n"
            << "rotation " << rotation.angle() * 180.0 / M_PI << " deg, translation [" << T(0, 3)
            << ", " << T(1, 3) << ", " << T(2, 3) << "] m, scale " << std::setprecision(6) << scale
            << std::setprecision(3) << "\n"
            << "residuals: rms " << file.rms_mm << " mm, max " << worst << " mm (point "
            << worst_point << ") over " << file.residuals_mm.size() << "\n";
  // A small rms can hide one point far off (an outlier the fit set aside, or a bad capture):
  // the verdict weighs the worst point as well.
  std::ostringstream why;
  why << std::fixed << std::setprecision(3);
  if (file.rms_mm > max_rms_mm) {
    why << "rms " << file.rms_mm << " mm is over --max-rms-mm " << max_rms_mm;
  } else if (worst > max_point_mm) {
    why << "point " << worst_point << " is " << worst << " mm off, over --max-point-mm "
        << max_point_mm << " (rms " << file.rms_mm << " mm is within " << max_rms_mm << ")";
  }
  if (!why.str().empty()) {
    std::cout << "quality: poor (" << why.str() << ")\n";
    throw CommandFailed(path + ": quality poor: " + why.str(), kExitFailure);
  }
  std::cout << "quality: good (rms within " << max_rms_mm << " mm, every point within "
            << max_point_mm << " mm)\n";
}

}  // namespace

void add_calibrate_stereo_command(CLI::App* calibrate);  // command_calibrate_stereo.cpp

void add_calibrate_command(CLI::App& app) {
  auto* calibrate =
      app.add_subcommand("calibrate", "Calibrate a camera, the screen pose or points");
  calibrate->require_subcommand(1);

  auto c = std::make_shared<CameraOptions>();
  auto* camera =
      calibrate->add_subcommand("camera", "Camera intrinsics from views of a printed board");
  camera->add_option("--board", c->board, "Board description (from chaserig board)")
      ->required()
      ->check(CLI::ExistingFile);
  camera->add_option("--images", c->images, "Directory of board photos")
      ->check(CLI::ExistingDirectory);
  camera->add_option("--device", c->device, "Live camera, camera:N");
  camera->add_option("--views", c->views, "Live: views to collect")
      ->capture_default_str()
      ->check(CLI::Range(3, 1000));
  camera->add_option("--interval-s", c->interval_s, "Live: seconds between views")
      ->capture_default_str();
  camera
      ->add_option("--max-view-rms-px", c->max_view_rms_px, "Drop views over max(this, 3x median)")
      ->capture_default_str();
  camera->add_flag("--k3", c->fit_k3,
                   "Also fit k3 (default: fixed at 0; needs many views reaching the corners)");
  camera->add_option("--out", c->out, "CAMERA_JSON to write")->required();
  add_detect_options(camera, c->detect);
  camera->callback([c] { run_camera(*c); });

  auto s = std::make_shared<ScreenOptions>();
  auto* screen =
      calibrate->add_subcommand("screen", "Camera pose to the screen from on-screen tags");
  screen->add_option("--camera", s->camera, "CAMERA_JSON")->required()->check(CLI::ExistingFile);
  screen->add_option("--layout", s->layout, "Layout of the tag pattern on screen")
      ->required()
      ->check(CLI::ExistingFile);
  screen->add_option("--images", s->images, "Photos of the screen (camera not moved)")
      ->check(CLI::ExistingFile);
  screen->add_option("--device", s->device, "Live camera, camera:N");
  screen->add_option("--frames", s->frames, "Live: frames to average over")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  screen->add_option("--max-rms-mm", s->max_rms_mm, "Refuse over this rms residual")
      ->capture_default_str();
  screen->add_option("--out", s->out, "CALIB_JSON to write")->required();
  add_detect_options(screen, s->detect);
  screen->callback([s] { run_screen(*s); });

  auto p = std::make_shared<PointsOptions>();
  auto* points =
      calibrate->add_subcommand("points", "Capture-to-screen registration from point pairs");
  points->add_option("--points", p->points, "Table: capture_x,y,z,screen_x,y,z per line (m)")
      ->check(CLI::ExistingFile);
  points->add_option("--device", p->device,
                     "Live: the tracked fingertip's device URI; targets are shown one at a time");
  points->add_option("--targets", p->targets, "Live: number of targets")
      ->capture_default_str()
      ->check(CLI::Range(3, 100));
  points->add_option("--margin-mm", p->margin_mm, "Live: target margin from the display edges")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  points->add_option("--hold-s", p->capture.still.window_s, "Live: how long a point is held")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 10.0));
  points
      ->add_option("--max-spread-mm", p->capture.still.max_spread_mm,
                   "Live: every held sample within this of the held mean")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  points
      ->add_option("--min-move-mm", p->capture.min_move_mm,
                   "Live: the fingertip must first move this far after a target appears")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  points->add_option("--timeout-s", p->capture.timeout_s, "Live: skip a target after this")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  points
      ->add_option("--display", p->display,
                   "Live: display geometry JSON (default: with a window, the size the monitor "
                   "reports; headless, the paper's 40-inch 1920x1080 panel)")
      ->check(CLI::ExistingFile);
  points->add_option("--seed", p->seed, "Live: seed for a simulated device (default: a fresh one)");
  add_presenter_options(points, p->presenter);
  points->add_option("--save-points", p->save_points,
                     "Live: also write the captured pairs as a --points table");
  points->add_flag("--scale", p->with_scale, "Also estimate a scale (capture units not metres)");
  points->add_option("--inlier-mm", p->registration.inlier_mm, "Pairs further off are outliers")
      ->capture_default_str();
  points->add_option("--max-rms-mm", p->registration.max_rms_mm, "Refuse over this rms residual")
      ->capture_default_str();
  points->add_option("--out", p->out, "CALIB_JSON to write")->required();
  points->callback([p] { run_points(*p); });

  auto check_path = std::make_shared<std::string>();
  auto check_rms = std::make_shared<double>(5.0);
  auto* check =
      calibrate->add_subcommand("check", "Validate a calibration file and print its quality");
  check->add_option("CALIB_JSON", *check_path, "Calibration file")->required();
  auto check_point = std::make_shared<double>(cal::RegistrationOptions{}.inlier_mm);
  check->add_option("--max-rms-mm", *check_rms, "Quality limit on the rms residual")
      ->capture_default_str();
  check
      ->add_option("--max-point-mm", *check_point,
                   "Quality limit on the worst point's residual (as --inlier-mm)")
      ->capture_default_str();
  check->callback(
      [check_path, check_rms, check_point] { run_check(*check_path, *check_rms, *check_point); });
  add_calibrate_stereo_command(calibrate);
}

}  // namespace chaserig::experiments
