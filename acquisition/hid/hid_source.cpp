// The hid: source (transport -> raw capture -> report parser -> samples) and its scheme: URI
// forms, declared options, discovery, and replay of hid-recorder files through the same parser.
#include "acquisition/hid/hid_source.hpp"

#include <charconv>
#include <cmath>
#include <iostream>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/dataset/recorded_stimulus.hpp"
#include "fitting/core/errors.hpp"

namespace chaserig::acquisition {
namespace hid {
namespace {

struct TestHook {
  TransportFactory factory;
  bool paced_by_world = true;
};
TestHook& test_hook() {
  static TestHook hook;
  return hook;
}

const char* name_of(Application a) { return a == Application::Pen ? "pen" : "touch"; }

std::optional<std::array<double, 2>> parse_surface(const std::string& text,
                                                   const std::string& where) {
  const auto x = text.find('x');
  double w = 0, h = 0;
  auto number = [](const std::string& s, double& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && v > 0 && v < 10000;
  };
  if (x == std::string::npos || !number(text.substr(0, x), w) || !number(text.substr(x + 1), h)) {
    throw std::invalid_argument(where +
                                ": surface_mm must be WIDTHxHEIGHT in mm (e.g. 344.6x215.4)"
                                ", not '" +
                                text + "'");
  }
  return std::array<double, 2>{w, h};
}

// The options a recording was made with, from its `# ChaseRig:` line, so a replay parses alike.
SourceOptions options_of_recording(const Recording& rec, const std::string& uri) {
  SourceOptions o;
  o.uri = uri;
  const auto get = [&](const char* k) -> std::optional<std::string> {
    const auto it = rec.chaserig.find(k);
    return it == rec.chaserig.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
  if (const auto u = get("usage")) {
    if (*u == "pen") o.layout.application = Application::Pen;
    if (*u == "touch") o.layout.application = Application::Touch;
  }
  if (const auto s = get("surface_mm")) o.layout.surface_mm = parse_surface(*s, uri);
  o.map_display = get("map") == std::optional<std::string>("display");
  return o;
}

std::string mm_text(const std::array<double, 2>& mm) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%gx%g", mm[0], mm[1]);
  return buf;
}

}  // namespace

SourceOptions source_options(const DeviceUri& uri, const DeviceOptions& options) {
  SourceOptions o;
  o.uri = uri.text();
  const std::string usage = options.text("usage");
  if (usage == "pen") o.layout.application = Application::Pen;
  if (usage == "touch") o.layout.application = Application::Touch;
  if (const auto s = options.given_text("surface_mm")) {
    o.layout.surface_mm = parse_surface(*s, "device '" + uri.text() + "'");
  }
  o.map_display = options.text("map") == "display";
  return o;
}

void set_transport_for_tests(TransportFactory factory, bool paced_by_world) {
  test_hook() = {std::move(factory), paced_by_world};
}

HidSource::HidSource(std::unique_ptr<Transport> transport, SourceOptions options,
                     const SourceContext& ctx, std::optional<RecordedStimulus> stimulus)
    : transport_(std::move(transport)),
      options_(std::move(options)),
      clock_(ctx.clock),
      output_(ctx.output),
      stimulus_(std::move(stimulus)) {
  if (!clock_) throw std::invalid_argument("hid: needs a rig clock");
  identity_ = transport_->open(clock_->now());
  open_ = true;
  Layout layout = make_layout(parse_descriptor(identity_.descriptor), options_.layout);
  for (const auto& w : layout.warnings)
    std::cerr << "chaserig: warning: " << options_.uri << ": " << w << "\n";
  if (options_.map_display) {
    // The recording's display when replaying one, else the run's.
    const auto& d = stimulus_ ? stimulus_->display : nlohmann::json();
    if (d.is_object() && d.contains("width_m") && d.contains("height_m")) {
      display_m_ = {d["width_m"].get<double>(), d["height_m"].get<double>()};
    } else if (ctx.display_size_m) {
      display_m_ = *ctx.display_size_m;
    } else {
      throw std::invalid_argument(options_.uri + ": map=display needs the run's display geometry");
    }
  }
  info_.uri = options_.uri;
  info_.scheme = "hid";
  info_.tracking_system = "hid";
  info_.manufacturer = "HID";
  char ids[32];
  std::snprintf(ids, sizeof ids, "%04x:%04x", identity_.vid, identity_.pid);
  info_.model = (identity_.name.empty() ? std::string("HID digitizer") : identity_.name) + " (" +
                ids + ", " + name_of(layout.application) + ")";
  info_.live = transport_->live();
  info_.channels.pressure = layout.has_pressure;
  info_.channels.tilt = layout.has_tilt;
  info_.channels.tilt_units = layout.tilt_in_degrees ? "deg" : "n/a";
  info_.channels.tip = true;
  info_.channels.in_range = true;
  info_.position_frame = options_.map_display ? PositionFrame::Screen : PositionFrame::Capture;
  parser_.emplace(std::move(layout));
}

HidSource::~HidSource() { stop(); }

void HidSource::start(TimeNs origin_ns) {
  // The stream's times count from the session start, over every reopen.
  if (!start_ns_) start_ns_ = origin_ns;
  const DeviceIdentity again = transport_->open(*start_ns_);
  open_ = true;
  if (again.descriptor != identity_.descriptor) {
    throw DeviceError(options_.uri + ": the device came back with another report descriptor");
  }
  if (transport_->live() && output_ && output_->keep_raw && !raw_) {
    const SessionPaths paths = output_->paths(to_bids_label(info_.tracking_system));
    std::map<std::string, std::string> facts{{"usage", name_of(parser_->layout().application)},
                                             {"map", options_.map_display ? "display" : "capture"}};
    if (options_.layout.surface_mm) facts["surface_mm"] = mm_text(*options_.layout.surface_mm);
    raw_ = std::make_unique<RecordingWriter>(paths.raw_capture("hid"), identity_, facts);
  }
}

nlohmann::json HidSource::session_facts() const {
  return {{"URI", options_.uri},
          {"Reports", stats_.reports},
          {"MalformedReportsSkipped", stats_.malformed},
          {"OtherApplicationReports", stats_.other}};
}

void HidSource::stop() {
  if (open_) transport_->close();
  open_ = false;
}

void HidSource::warn_malformed(ReportResult why, std::size_t length, std::uint8_t id) {
  ++stats_.malformed;
  // The first few in full, then one line per thousand, so a broken stream cannot flood the log.
  if (stats_.malformed > 10 && stats_.malformed % 1000 != 0) return;
  std::cerr << "chaserig: warning: " << options_.uri << ": report " << stats_.reports << " ("
            << length << " bytes, id " << static_cast<int>(id) << ") skipped: "
            << (why == ReportResult::UnknownId ? "unknown report id" : "wrong length") << " ("
            << stats_.malformed << " malformed so far)\n";
}

ReadStatus HidSource::read(Sample& out, TimeNs timeout_ns) {
  if (!open_ || !start_ns_) {
    error_ = "hid: read before start";
    return ReadStatus::Error;
  }
  const TimeNs deadline = clock_->now() + timeout_ns;
  for (;;) {
    const ReadStatus st = transport_->read(report_, std::max<TimeNs>(deadline - clock_->now(), 0));
    if (st != ReadStatus::Ok) {
      if (st == ReadStatus::Error) error_ = transport_->error();
      return st;
    }
    ++stats_.reports;
    // Microseconds since the session start, as the raw capture keeps them, so a replay of the
    // capture reproduces these times exactly.
    const std::int64_t us =
        std::max<std::int64_t>(0, (report_.arrival_ns - *start_ns_ + 500) / 1000);
    if (raw_) {
      try {
        raw_->write(us, report_.bytes);
      } catch (const OutputError& e) {
        // The samples matter more than their raw copy: the session goes on without it.
        std::cerr << "chaserig: warning: raw capture stopped: " << e.what() << "\n";
        raw_.reset();
      }
    }
    Reading r;
    const ReportResult res = parser_->parse(report_.bytes, r);
    if (res == ReportResult::Reading) {
      out = Sample{};
      out.host_time_ns = *start_ns_ + us * 1000;
      out.sequence = sequence_++;
      out.valid = r.valid;
      out.position_m = r.position_m;
      if (options_.map_display) {
        const auto& s = parser_->layout().surface_m;
        out.position_m = {r.position_m[0] / s[0] * display_m_[0],
                          r.position_m[1] / s[1] * display_m_[1], 0.0};
      }
      if (parser_->layout().has_pressure) out.pressure = r.pressure;
      if (r.valid) out.tilt = r.tilt;
      out.tip = r.tip;
      out.in_range = r.in_range;
      return ReadStatus::Ok;
    }
    if (res == ReportResult::Other) {
      ++stats_.other;
    } else {
      warn_malformed(res, report_.bytes.size(),
                     report_.bytes.empty() || !parser_->layout().numbered ? 0 : report_.bytes[0]);
    }
    if (clock_->now() >= deadline) return ReadStatus::Timeout;
  }
}

}  // namespace hid

namespace {

std::uint16_t hex16(const std::string& s, const std::string& uri) {
  unsigned v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 16);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || v > 0xFFFF) {
    throw std::invalid_argument("device '" + uri + "': '" + s +
                                "' is not a hexadecimal USB id (hid:VID:PID[:SERIAL])");
  }
  return static_cast<std::uint16_t>(v);
}

hid::HidapiTarget target_of(const DeviceUri& uri, const DeviceOptions& options,
                            const hid::SourceOptions& so) {
  hid::HidapiTarget t;
  t.prefer_touch = so.layout.application == hid::Application::Touch;
  if (const auto p = options.given_text("path")) {
    if (!uri.path().empty()) {
      throw std::invalid_argument("device '" + uri.text() + "': give VID:PID or path=, not both");
    }
    t.path = *p;
    return t;
  }
  const std::string& path = uri.path();
  const auto c1 = path.find(':');
  if (path.empty() || c1 == std::string::npos) {
    throw std::invalid_argument("device '" + uri.text() +
                                "': hid needs VID:PID[:SERIAL] or ?path=/dev/hidrawN");
  }
  const auto c2 = path.find(':', c1 + 1);
  t.vid = hex16(path.substr(0, c1), uri.text());
  t.pid = hex16(path.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1),
                uri.text());
  if (c2 != std::string::npos) t.serial = path.substr(c2 + 1);
  return t;
}

}  // namespace

DeviceScheme hid_scheme() {
  DeviceScheme s;
  s.scheme = "hid";
  s.summary =
      "a pen tablet or touch screen through hidraw, parsed from its report descriptor; every "
      "report kept as a hid-recorder raw capture under sourcedata/";
  s.example = "hid:056a:0383?usage=touch";
  s.options = {
      text_option("path", std::nullopt, "a hidraw node (/dev/hidrawN) instead of VID:PID"),
      choice_option("usage", {"auto", "pen", "touch"},
                    "which application of a composite device: auto takes the pen if present, "
                    "else the touch screen"),
      text_option("surface_mm", std::nullopt,
                  "WIDTHxHEIGHT of the active surface in mm, overriding the descriptor's units"),
      choice_option("map", {"capture", "display"},
                    "capture: the surface's own frame; display: a touch screen that is the "
                    "display, positions in the screen frame"),
  };
  s.open = [](const DeviceUri& uri, const DeviceOptions& options,
              const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("hid: needs a rig clock");
    const hid::SourceOptions so = hid::source_options(uri, options);
    if (const auto& hook = hid::test_hook(); hook.factory) {
      return std::make_unique<hid::HidSource>(hook.factory(*ctx.clock), so, ctx);
    }
    return std::make_unique<hid::HidSource>(
        hid::hidapi_transport(target_of(uri, options, so), *ctx.clock), so, ctx);
  };
  s.discover = [] { return hid::discover_hidapi(); };
  s.paced_by_world = [](const DeviceUri&, const DeviceOptions&) {
    return !hid::test_hook().factory || hid::test_hook().paced_by_world;
  };
  s.reads_raw = [](const std::filesystem::path& p) { return hid::looks_like_recording(p); };
  s.open_raw = [](const std::filesystem::path& p, const DeviceOptions&,
                  const SourceContext& ctx) -> std::unique_ptr<Source> {
    if (!ctx.clock) throw std::invalid_argument("replay: needs a rig clock");
    hid::Recording rec = hid::read_recording(p);
    const hid::SourceOptions so = hid::options_of_recording(rec, "replay:" + p.string());
    std::optional<RecordedStimulus> stimulus;
    if (const auto session = session_of_raw_capture(p)) stimulus = recorded_stimulus_of(*session);
    return std::make_unique<hid::HidSource>(hid::recording_transport(std::move(rec), *ctx.clock),
                                            so, ctx, std::move(stimulus));
  };
  return s;
}

}  // namespace chaserig::acquisition
