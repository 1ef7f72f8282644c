// The `hid:` device: pen tablets and touch screens through hidraw, parsed generically from their
// report descriptor, with every live report kept as a hid-recorder raw capture that `replay:`
// runs through the same parser. hid_scheme() is the driver's one public entry point; the rest of
// this header is the seam tests use to put a transport of their own underneath.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "acquisition/device_scheme.hpp"
#include "acquisition/hid/hid_report.hpp"
#include "acquisition/hid/hid_transport.hpp"

namespace chaserig::acquisition {

// hid:VID:PID[:SERIAL] or hid:?path=/dev/hidrawN, with usage=auto|pen|touch,
// surface_mm=WxH and map=capture|display.
DeviceScheme hid_scheme();

namespace hid {

struct SourceOptions {
  LayoutOptions layout;
  bool map_display = false;  // a touch screen that is the display: positions in the screen frame
  std::string uri = "hid:";
};

struct SourceStats {
  std::uint64_t reports = 0;    // every report that arrived
  std::uint64_t malformed = 0;  // wrong length or unknown id: skipped
  std::uint64_t other = 0;      // reports of the device's other applications
};

class HidSource final : public Source {
 public:
  // Opens the transport once for the descriptor; throws chaserig::InputError for a descriptor
  // that is malformed or has no pen or touch position, DeviceError when the device cannot open.
  HidSource(std::unique_ptr<Transport> transport, SourceOptions options, const SourceContext& ctx,
            std::optional<RecordedStimulus> stimulus = std::nullopt);
  ~HidSource() override;

  const SourceInfo& info() const override { return info_; }
  void start(TimeNs origin_ns) override;
  ReadStatus read(Sample& out, TimeNs timeout_ns) override;
  void stop() override;
  std::string error() const override { return error_; }
  DeviceReturn await_return(TimeNs timeout_ns) override {
    return transport_->await_return(timeout_ns);
  }
  nlohmann::json session_facts() const override;
  const RecordedStimulus* recorded_stimulus() const override {
    return stimulus_ ? &*stimulus_ : nullptr;
  }
  const SourceStats& stats() const { return stats_; }

 private:
  void warn_malformed(ReportResult why, std::size_t length, std::uint8_t id);

  std::unique_ptr<Transport> transport_;
  SourceOptions options_;
  Clock* clock_;
  std::optional<SessionOutput> output_;
  std::optional<RecordedStimulus> stimulus_;
  DeviceIdentity identity_;
  std::optional<ReportParser> parser_;
  std::array<double, 2> display_m_{};  // map=display: the display's active area
  SourceInfo info_;
  std::unique_ptr<RecordingWriter> raw_;
  std::optional<TimeNs> start_ns_;  // the first start(): the session start, kept over reopens
  bool open_ = false;
  std::uint64_t sequence_ = 0;
  SourceStats stats_;
  ArrivedReport report_;
  std::string error_;
};

// The options a `hid:` URI gives, checked (surface_mm's form, usage).
SourceOptions source_options(const DeviceUri& uri, const DeviceOptions& options);

// Tests only (never reachable from a URI): `hid:` URIs open the transport this makes instead of
// hidapi, and `paced_by_world` says whether the run follows the world (false: a manual clock,
// which the transport drives). An empty factory restores hidapi.
using TransportFactory = std::function<std::unique_ptr<Transport>(Clock&)>;
void set_transport_for_tests(TransportFactory factory, bool paced_by_world);

}  // namespace hid
}  // namespace chaserig::acquisition
