// The operator console: one status line per progress report, warnings on lines of their own.
#include "experiments/operator_console.hpp"

#include <algorithm>
#include <cstdio>

namespace chaserig::experiments {

OperatorConsole::OperatorConsole(std::ostream& out, bool in_place, TerminalKeys& keys)
    : out_(out), in_place_(in_place), keys_(keys) {}

void OperatorConsole::begin_block(const std::string& name, int number, int count) {
  finish_line();
  block_ = name;
  last_plain_s_ = -1e9;
  window_start_s_ = 0.0;
  window_count_ = 0;
  rate_hz_ = -1.0;
  lost_warned_ = rate_warned_ = false;
  out_ << "block " << number << "/" << count << " " << name;
  if (keys_.available()) out_ << " (" << kKeysHelp << ")";
  out_ << "\n" << std::flush;
}

std::string OperatorConsole::progress_line(const std::string& block, const RunProgress& p,
                                           double rate_hz) {
  char left[32] = "open-ended";
  if (p.end_s)
    std::snprintf(left, sizeof left, "%6.1f s left", std::max(0.0, *p.end_s - p.elapsed_s));
  const double lost_pct =
      p.samples ? 100.0 * static_cast<double>(p.invalid) / static_cast<double>(p.samples) : 0.0;
  char rate[32] = "   n/a Hz";  // until a second has been seen
  if (rate_hz >= 0) std::snprintf(rate, sizeof rate, "%6.1f Hz", rate_hz);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s  %s  %s  %llu samples  %llu dropped  tracking lost %.1f %%",
                block.c_str(), left, rate, static_cast<unsigned long long>(p.samples),
                static_cast<unsigned long long>(p.dropped), lost_pct);
  return buf;
}

RunCommand OperatorConsole::progress(const RunProgress& p) {
  const std::uint64_t count = p.samples + p.dropped;
  if (p.elapsed_s - window_start_s_ >= 1.0) {
    rate_hz_ = static_cast<double>(count - window_count_) / (p.elapsed_s - window_start_s_);
    window_start_s_ = p.elapsed_s;
    window_count_ = count;
  }
  const std::string line = progress_line(block_, p, rate_hz_);
  std::string warning;
  if (p.tracking_lost_s > kLostWarning_s && !lost_warned_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "warning: tracking lost for %.1f s", p.tracking_lost_s);
    warning = buf;
    lost_warned_ = true;
  }
  if (p.tracking_lost_s == 0.0) lost_warned_ = false;
  const bool slow =
      p.nominal_rate_hz > 0 && rate_hz_ >= 0 && rate_hz_ < kRateWarning * p.nominal_rate_hz;
  if (slow && !rate_warned_) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "warning: sample rate %.1f Hz, under 90 %% of nominal %.1f Hz",
                  rate_hz_, p.nominal_rate_hz);
    warning = buf;
    rate_warned_ = true;
  }
  if (!slow) rate_warned_ = false;
  if (!warning.empty()) {
    finish_line();
    out_ << warning << "\n";
  }
  if (in_place_) {
    out_ << "\r\033[K" << line << std::flush;
    line_open_ = true;
  } else if (p.elapsed_s - last_plain_s_ >= kPlainInterval_s) {
    out_ << line << "\n" << std::flush;
    last_plain_s_ = p.elapsed_s;
  }
  while (const auto key = keys_.poll()) {
    if (*key == 'p' || *key == 'P') return RunCommand::Pause;
    if (*key == 'a' || *key == 'A') return RunCommand::Abort;
    if (*key == 'q' || *key == 'Q') return RunCommand::Quit;
  }
  return RunCommand::Continue;
}

void OperatorConsole::after_run(stimulus::Presenter& presenter) {
  finish_line();
  if (after_run_) after_run_(presenter);
}

void OperatorConsole::finish_line() {
  if (!line_open_) return;
  out_ << "\n" << std::flush;
  line_open_ = false;
}

}  // namespace chaserig::experiments
