// `chaserig camera-latency --device camera:N`: the display-to-capture latency of a camera pointed
// at the monitor, from flashes of a patch, printed and written as JSON (a folder or a session's).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "acquisition/camera/camera_options.hpp"
#include "acquisition/camera/frame_transport.hpp"
#include "acquisition/clock.hpp"
#include "acquisition/device_options.hpp"
#include "acquisition/device_uri.hpp"
#include "experiments/camera_latency.hpp"
#include "experiments/camera_latency_file.hpp"
#include "experiments/commands.hpp"
#include "experiments/presenter_choice.hpp"
#include "experiments/run_seed.hpp"
#include "experiments/window_flash_display.hpp"
#include "fitting/core/json_file.hpp"
#include "stimulus/gl_window.hpp"

namespace chaserig::experiments {
namespace {

namespace camera = acquisition::camera;

struct LatencyArgs {
  std::string device;
  int flashes = 30;
  std::optional<std::uint64_t> seed;
  WindowChoice window;
  double patch_mm = 0;
  double timeout_s = 1.0;
  std::string out = ".";
  std::string session_dir;
};

std::unique_ptr<camera::FrameTransport> open_camera(const std::string& device, int& index,
                                                    acquisition::Clock& clock) {
  const auto uri = acquisition::DeviceUri::parse(device);
  const auto given = camera::device_index(uri.path());
  if (uri.scheme() != "camera" || !given) {
    std::string message = "--device: ";
    message += device;
    message += ": the latency test needs a live camera, camera:N or camera:/dev/videoN";
    throw std::invalid_argument(message);
  }
  index = *given;
  const acquisition::DeviceOptions options(uri, camera::capture_options());
  auto transport = camera::v4l2_transport(index, camera::capture_settings(options, device), clock);
  transport->open(clock.now());
  return transport;
}

stimulus::GlWindow open_window(const WindowChoice& choice) {
  stimulus::WindowOptions w;
  w.monitor = choice.monitor_index();
  w.title = "ChaseRig camera latency";
  try {
    return stimulus::GlWindow(w);
  } catch (const stimulus::DisplayUnavailable& e) {
    throw stimulus::DisplayUnavailable(e.reason(),
                                       "; camera-latency flashes a fullscreen window: run it on "
                                       "the monitor the camera looks at");
  }
}

double patch_px(const stimulus::GlWindow& window, double patch_mm) {
  if (patch_mm <= 0) return 0.0;
  if (window.monitor_width_mm() <= 0) {
    throw std::invalid_argument(
        "--patch-mm: the monitor reports no physical size; leave it out to flash the whole "
        "screen");
  }
  return patch_mm * window.monitor_width_px() / window.monitor_width_mm();
}

std::string ms(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", v);
  return text;
}

void print(const LatencyResult& r, const LatencySetup& setup, std::ostream& out) {
  const LatencySummary& s = r.summary;
  out << "camera    " << setup.device << " (" << setup.camera << ", " << setup.width_px << "x"
      << setup.height_px << ", frame times: " << setup.frame_stamp << ")\n";
  out << "display   flips stamped " << setup.flip_stamp << ", patch " << setup.patch << "\n";
  out << "levels    dark " << std::lround(r.dark_level) << ", bright "
      << std::lround(r.bright_level) << " grey levels over " << r.patch_pixels << " pixels\n";
  out << "latency   median " << ms(s.median_ms) << ", IQR " << ms(s.p75_ms - s.p25_ms) << ", SD "
      << ms(s.sd_ms) << ", min " << ms(s.min_ms) << ", max " << ms(s.max_ms) << " (" << s.seen
      << " of " << r.flashes.size() << " flashes seen)\n";
  out << "frames    period " << ms(r.frame_period_ms)
      << ": the latency's resolution (flip to the start of the first frame that saw it)\n";
}

void run(const LatencyArgs& a) {
  const std::filesystem::path file =
      a.session_dir.empty() ? folder_latency_path(a.out) : session_latency_path(a.session_dir);
  acquisition::SteadyClock clock;
  // The camera first: a missing one is reported without a window flashing up.
  int index = 0;
  const auto transport = open_camera(a.device, index, clock);
  stimulus::GlWindow window = open_window(a.window);
  WindowFlashDisplay display(window, clock, patch_px(window, a.patch_mm));

  LatencySetup setup;
  setup.device = a.device;
  setup.camera = transport->name();
  setup.frame_stamp = camera::to_string(transport->stamp());
  setup.width_px = transport->size().width;
  setup.height_px = transport->size().height;
  setup.nominal_fps = transport->nominal_fps();
  setup.flip_stamp =
      window.has_oml_sync() ? "GLX_OML_sync_control vblank" : "after swap and glFinish";
  setup.refresh_hz = window.nominal_refresh_hz();
  setup.fullscreen = window.fullscreen();
  setup.patch = a.patch_mm > 0 ? std::to_string(std::lround(a.patch_mm)) + " mm square, centred"
                               : std::string("whole screen");
  setup.options.flashes = a.flashes;
  setup.options.seed = seed_or_fresh(a.seed);
  setup.options.timeout_s = a.timeout_s;
  print_seed(setup.options.seed, a.seed.has_value(), std::cout);

  const LatencyResult result = measure_camera_latency(display, *transport, clock, setup.options);
  transport->close();
  print(result, setup, std::cout);
  std::filesystem::create_directories(file.parent_path());
  write_json_atomically(file, latency_json(result, setup));
  std::cout << "written   " << file.string() << "\n";
}

}  // namespace

void add_camera_latency_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "camera-latency",
      "Measure a camera's display-to-capture latency: point it at the monitor, the patch flashes");
  auto a = std::make_shared<LatencyArgs>();
  cmd->add_option("--device", a->device,
                  "The camera: camera:N or camera:/dev/videoN (with its "
                  "capture options, e.g. camera:0?fps=60)")
      ->required();
  cmd->add_option("--flashes", a->flashes, "Flashes to time")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the dark intervals (default: a fresh one)");
  add_window_options(cmd, a->window);
  cmd->add_option("--patch-mm", a->patch_mm,
                  "A centred square of this side flashes (default: "
                  "the whole screen)")
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--timeout", a->timeout_s, "Seconds a flash may take to be seen")
      ->check(CLI::Range(0.05, 10.0))
      ->capture_default_str();
  auto* out =
      cmd->add_option("--out", a->out, "Folder for camera_latency.json")->capture_default_str();
  cmd->add_option("--session-dir", a->session_dir,
                  "A session folder DATASET/sub-ID/ses-ID: write under "
                  "DATASET/derivatives/chaserig-latency/")
      ->check(CLI::ExistingDirectory)
      ->excludes(out);
  cmd->callback([a] { run(*a); });
}

}  // namespace chaserig::experiments
