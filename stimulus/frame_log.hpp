// The frame-interval log of a presenter: every flip's time and counter, the measured refresh rate
// and the dropped frames (an interval over 1.5 refresh periods), as Psychtoolbox reports them.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "stimulus/gl_window.hpp"

namespace chaserig::stimulus {

class FrameLog {
 public:
  // `nominal_refresh_hz` sets the drop threshold; 0 (unknown) uses the measured rate instead.
  explicit FrameLog(double nominal_refresh_hz = 0.0) : nominal_hz_(nominal_refresh_hz) {}

  void add(const FlipStamp& flip) { flips_.push_back(flip); }
  const std::vector<FlipStamp>& flips() const { return flips_; }

  // From the median interval, so a few long frames do not bias it; 0 with fewer than 2 flips.
  double measured_refresh_hz() const;
  double period_s() const;  // nominal if known, else measured; 0 when neither
  // Intervals longer than 1.5 periods, and the frames they skipped (a 3-period gap drops 2).
  std::int64_t long_intervals() const;
  std::int64_t dropped_frames() const;
  // {"Frames", "RefreshRate_Hz", "NominalRefreshRate_Hz", "DroppedFrames", "LongIntervals",
  //  "FrameInterval_ms": {"Mean", "SD", "Max"}}
  nlohmann::json summary() const;

 private:
  std::vector<double> intervals_s() const;
  double nominal_hz_;
  std::vector<FlipStamp> flips_;
};

// The full log as TSV (frame, onset in s since `t0`, interval in ms, 1 where the interval was a
// drop); throws std::runtime_error naming the file when it cannot be written.
void write_frame_log(const FrameLog& log, TimeNs t0, const std::filesystem::path& tsv);

}  // namespace chaserig::stimulus
