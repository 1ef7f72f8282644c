// The camera drivers' declared options and their parsing into tracker and capture settings.
#include "acquisition/camera/camera_options.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <stdexcept>

namespace chaserig::acquisition::camera {

std::vector<DeviceOption> tracker_options() {
  return {
      choice_option("detector", {"blob", "apriltag"},
                    "blob: a bright or coloured marker; apriltag: a small tag on the fingertip"),
      number_option("marker_mm", 10, 0, 200, "mm",
                    "the marker's diameter (or tag's side) at the plane: the blob nearest this "
                    "size starts the track, one over 3 times off it never does; 0: any size"),
      choice_option("window", {"on", "off"},
                    "search a window around the predicted position first (off: every frame whole)"),
      number_option("threshold", 160, 1, 255, "",
                    "blob, brightness mode: grey level (0-255) a marker pixel reaches"),
      text_option("hue", std::nullopt,
                  "blob, colour mode: hue range H1-H2 in degrees (e.g. 100-140; 340-20 for red)"),
      number_option("min_saturation", 80, 0, 255, "", "blob, colour mode: least saturation"),
      number_option("min_value", 60, 0, 255, "", "blob, colour mode: least value (brightness)"),
      number_option("min_px", 3, 1, 2000, "px", "blob: smallest marker diameter"),
      number_option("max_px", 120, 1, 4000, "px", "blob: largest marker diameter"),
      text_option("family", std::string("tag36h11"), "apriltag: the tag family"),
      integer_option("tag_id", -1, -1, 100000, "apriltag: the fingertip's tag id (-1: any)"),
      number_option("decimate", 2, 1, 8, "", "apriltag: quad search on an image this much smaller"),
      integer_option("threads", 2, 1, 16, "apriltag: detector threads"),
  };
}

std::vector<DeviceOption> capture_options() {
  return {
      integer_option("width", 0, 0, 8192, "capture width in pixels (0: the camera's default)"),
      integer_option("height", 0, 0, 8192, "capture height in pixels (0: the camera's default)"),
      number_option("fps", 0, 0, 1000, "Hz", "frame rate to ask for (0: the camera's default)"),
      number_option("exposure", 0, 0, 100000, "",
                    "manual exposure in V4L2 units of 100 us (0: automatic)"),
      text_option("format", std::nullopt, "pixel format as a FourCC, e.g. MJPG or YUYV"),
  };
}

TrackerConfig tracker_config(const DeviceUri& uri, const DeviceOptions& o) {
  TrackerConfig c;
  c.detector = o.text("detector");
  if (o.number("marker_mm") > 0) c.marker_m = o.number("marker_mm") * 1e-3;
  c.window = o.text("window") == "on";
  c.blob.threshold = o.number("threshold");
  if (const auto h = o.given_text("hue")) c.blob.hue_deg = parse_hue_range(*h, uri.text());
  c.blob.min_saturation = o.number("min_saturation");
  c.blob.min_value = o.number("min_value");
  c.blob.min_diameter_px = o.number("min_px");
  c.blob.max_diameter_px = o.number("max_px");
  if (c.blob.min_diameter_px > c.blob.max_diameter_px) {
    throw std::invalid_argument(uri.text() + ": min_px is larger than max_px");
  }
  c.tag.detector.family = o.text("family");
  c.tag.detector.decimate = o.number("decimate");
  c.tag.detector.threads = static_cast<int>(o.integer("threads"));
  c.tag.id = static_cast<int>(o.integer("tag_id"));
  return c;
}

CameraSettings capture_settings(const DeviceOptions& o, const std::string& uri) {
  CameraSettings s;
  s.width = static_cast<int>(o.integer("width"));
  s.height = static_cast<int>(o.integer("height"));
  s.fps = o.number("fps");
  if (o.number("exposure") > 0) s.exposure = o.number("exposure");
  if (const auto f = o.given_text("format")) {
    if (f->size() != 4) throw std::invalid_argument(uri + ": format must be a FourCC of 4 letters");
    s.fourcc = *f;
  }
  return s;
}

MarkerTracker make_tracker(const TrackerConfig& c, std::optional<double> expected_size_px) {
  std::unique_ptr<MarkerDetector> detector;
  if (c.detector == "apriltag") {
    detector = std::make_unique<TagMarkerDetector>(c.tag);
  } else {
    detector = std::make_unique<BlobDetector>(c.blob);
  }
  return MarkerTracker(std::move(detector), c.window, c.marker_m ? expected_size_px : std::nullopt);
}

std::optional<int> device_index(const std::string& text) {
  std::string digits = text;
  if (text.rfind("/dev/video", 0) == 0) digits = text.substr(10);
  int index = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    return std::nullopt;
  }
  return index;
}

std::string uri_encoded(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace chaserig::acquisition::camera
