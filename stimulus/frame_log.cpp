// Interval statistics over the whole log; computed on demand at session end, never per frame.
#include "stimulus/frame_log.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/core/statistics.hpp"

namespace chaserig::stimulus {

std::vector<double> FrameLog::intervals_s() const {
  std::vector<double> out;
  for (std::size_t k = 1; k < flips_.size(); ++k) {
    out.push_back(acquisition::seconds_from_ns(flips_[k].time_ns - flips_[k - 1].time_ns));
  }
  return out;
}

double FrameLog::measured_refresh_hz() const {
  std::vector<double> dt = intervals_s();
  if (dt.empty()) return 0.0;
  const double median_s = median(std::move(dt));
  return median_s > 0.0 ? 1.0 / median_s : 0.0;
}

double FrameLog::period_s() const {
  if (nominal_hz_ > 0.0) return 1.0 / nominal_hz_;
  const double hz = measured_refresh_hz();
  return hz > 0.0 ? 1.0 / hz : 0.0;
}

std::int64_t FrameLog::long_intervals() const {
  const double p = period_s();
  if (p <= 0.0) return 0;
  std::int64_t n = 0;
  for (double dt : intervals_s()) n += dt > 1.5 * p ? 1 : 0;
  return n;
}

std::int64_t FrameLog::dropped_frames() const {
  const double p = period_s();
  if (p <= 0.0) return 0;
  std::int64_t n = 0;
  for (double dt : intervals_s()) {
    if (dt > 1.5 * p) n += static_cast<std::int64_t>(std::lround(dt / p)) - 1;
  }
  return n;
}

nlohmann::json FrameLog::summary() const {
  const std::vector<double> dt = intervals_s();
  double mean = 0.0, sd = 0.0, max = 0.0;
  for (double d : dt) {
    mean += d;
    max = std::max(max, d);
  }
  if (!dt.empty()) mean /= static_cast<double>(dt.size());
  for (double d : dt) sd += (d - mean) * (d - mean);
  if (dt.size() > 1) sd = std::sqrt(sd / static_cast<double>(dt.size() - 1));
  return {{"Frames", flips_.size()},
          {"RefreshRate_Hz", measured_refresh_hz()},
          {"NominalRefreshRate_Hz", nominal_hz_},
          {"DroppedFrames", dropped_frames()},
          {"LongIntervals", long_intervals()},
          {"FrameInterval_ms", {{"Mean", mean * 1e3}, {"SD", sd * 1e3}, {"Max", max * 1e3}}}};
}

void write_frame_log(const FrameLog& log, TimeNs t0, const std::filesystem::path& tsv) {
  std::filesystem::create_directories(tsv.parent_path());
  std::ofstream out(tsv);
  if (!out) throw std::runtime_error(tsv.string() + ": cannot write the frame log");
  out << "frame\tonset\tinterval_ms\tdropped\n";
  const double period = log.period_s();
  const auto& f = log.flips();
  char row[128];
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double dt = k ? acquisition::seconds_from_ns(f[k].time_ns - f[k - 1].time_ns) : 0.0;
    std::snprintf(row, sizeof row, "%lld\t%.9f\t%s\t%d\n", static_cast<long long>(f[k].frame),
                  acquisition::seconds_from_ns(f[k].time_ns - t0),
                  k ? std::to_string(dt * 1e3).c_str() : "n/a",
                  k && period > 0 && dt > 1.5 * period ? 1 : 0);
    out << row;
  }
  if (!out) throw std::runtime_error(tsv.string() + ": cannot write the frame log");
}

}  // namespace chaserig::stimulus
