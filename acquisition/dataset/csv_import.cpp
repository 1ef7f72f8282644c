// CSV import: delimiter detection (comma, tab, semicolon or blanks), header detection, unit
// conversion, plausibility warnings, and the session written through the ordinary writer.
#include "acquisition/dataset/csv_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/delimited_text.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/sample_rate.hpp"

namespace chaserig::acquisition {

namespace {

// The run fact that says, in words, which frame the importer was told the positions are in.
const char* frame_note(PositionFrame f) {
  switch (f) {
    case PositionFrame::Screen:
      return "the screen frame (as stated by --frame screen)";
    case PositionFrame::Capture:
      return "the source's own capture frame (not calibrated to the screen)";
    case PositionFrame::Unknown:
      return "not known: the source's frame was not stated (--frame)";
  }
  return "not known";
}
bool all_numeric(const std::vector<std::string>& fields) {
  double v;
  for (const auto& f : fields) {
    if (!f.empty() && !parse_finite_double(f, v) && f != "nan" && f != "NaN") return false;
  }
  return !fields.empty();
}

}  // namespace

CsvImportResult import_csv(const std::filesystem::path& csv, const CsvImportOptions& o,
                           const SessionPaths& out) {
  if (o.pos_cols.size() < 2 || o.pos_cols.size() > 3) {
    throw InputError("--pos-cols: give 2 or 3 columns");
  }
  const std::vector<std::string> lines = read_lines(csv).lines;
  std::size_t first = 0;
  if (o.skip_rows >= 0) {
    first = static_cast<std::size_t>(o.skip_rows);
  } else {
    while (first < lines.size() &&
           (lines[first].empty() ||
            !all_numeric(split_fields(lines[first], detect_delimiter(lines[first]))))) {
      ++first;
    }
  }
  if (first >= lines.size()) throw InputError(csv.string() + ": no data rows");
  const Delimiter delimiter = detect_delimiter(lines[first]);
  const int max_col = std::max(o.time_col, *std::max_element(o.pos_cols.begin(), o.pos_cols.end()));

  std::vector<double> t_s;
  std::vector<std::array<double, 3>> p_m;
  std::vector<bool> valid;
  for (std::size_t i = first; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string::npos) continue;
    const auto f = split_fields(lines[i], delimiter);
    if (static_cast<int>(f.size()) < max_col) {
      throw line_error(csv, i + 1,
                       "has " + std::to_string(f.size()) + " columns, column " +
                           std::to_string(max_col) + " is needed");
    }
    double t = 0.0;
    if (!parse_finite_double(f[static_cast<std::size_t>(o.time_col - 1)], t)) {
      throw line_error(csv, i + 1,
                       "time column " + std::to_string(o.time_col) + " is not a number: '" +
                           f[static_cast<std::size_t>(o.time_col - 1)] + "'");
    }
    t *= o.time_scale;
    if (!t_s.empty() && t < t_s.back()) {
      throw line_error(csv, i + 1,
                       "time goes backwards (" + std::to_string(t) + " s after " +
                           std::to_string(t_s.back()) + " s)");
    }
    std::array<double, 3> p{};
    bool ok = true;
    for (std::size_t k = 0; k < o.pos_cols.size(); ++k) {
      double v = 0.0;
      ok = ok && parse_finite_double(f[static_cast<std::size_t>(o.pos_cols[k] - 1)], v);
      p[k] = v * o.pos_scale;
    }
    t_s.push_back(t);
    p_m.push_back(p);
    valid.push_back(ok);
  }
  if (t_s.size() < 2) throw InputError(csv.string() + ": fewer than 2 data rows");

  CsvImportResult r;
  r.paths = out;
  // The sidecar's SamplingFrequency: the mean rate of the regular steps (times on a millisecond
  // clock, 4 and 5 ms at 240 Hz, have a median rate of 250 Hz).
  r.rate_hz = mean_step_rate_hz(t_s);
  if (!(r.rate_hz > 0.0)) {
    throw InputError(csv.string() + ": time column " + std::to_string(o.time_col) +
                     " does not advance (median step 0)");
  }
  // Hand trackers sample at tens of Hz to a few kHz; outside that, the time unit is wrong (a
  // millisecond column read as seconds gives 1000 times too low a rate).
  if (r.rate_hz > kMaxPlausibleRate_hz || r.rate_hz < kMinPlausibleRate_hz) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", r.rate_hz);
    r.warnings.push_back("sample rate " + std::string(rate) +
                         " Hz is implausible for a motion tracker (expected 20 Hz to 10 kHz): "
                         "check --time-unit (s or ms)");
  }
  double max_abs = 0.0;
  for (std::size_t i = 0; i < p_m.size(); ++i) {
    if (!valid[i]) continue;
    for (double v : p_m[i]) max_abs = std::max(max_abs, std::abs(v));
  }
  if (max_abs > 20.0) {
    r.warnings.push_back("positions reach " + std::to_string(max_abs) + " m: check --pos-unit");
  }

  SessionMetadata meta;
  meta.tracking_system_name = "imported from " + csv.filename().string();
  meta.manufacturer = "n/a";
  meta.nominal_rate_hz = r.rate_hz;
  meta.position_frame = o.position_frame;
  meta.chaserig = {{"ImportedFrom", csv.string()}, {"Frame", frame_note(o.position_frame)}};
  SessionWriter writer(out, meta);
  const double t0 = t_s.front();
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    writer.write_sample(t_s[i] - t0, p_m[i], valid[i]);
    r.invalid += !valid[i];
  }
  writer.close();
  r.rows = t_s.size();
  r.duration_s = t_s.back() - t0;
  return r;
}

}  // namespace chaserig::acquisition
