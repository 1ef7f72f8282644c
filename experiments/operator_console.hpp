// The operator's view of a study while it records: block, time left, live sample rate, drops and
// tracking loss, refreshed in place on a terminal (plain periodic lines otherwise), warnings
// when tracking is lost for over a second or the rate falls under 90 % of nominal, and keys.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "experiments/session_runner.hpp"
#include "experiments/terminal_keys.hpp"

namespace chaserig::experiments {

class OperatorConsole : public RunObserver {
 public:
  // `in_place`: `out` is a terminal (the line is redrawn); else a line every kPlainInterval_s.
  OperatorConsole(std::ostream& out, bool in_place, TerminalKeys& keys);

  void begin_block(const std::string& name, int number, int count);
  RunCommand progress(const RunProgress& p) override;
  void after_run(stimulus::Presenter& presenter) override;
  // What the study does on the presenter once a run is closed (the break message after it).
  void set_after_run(std::function<void(stimulus::Presenter&)> f) { after_run_ = std::move(f); }

  // The line as printed (without the terminal's redraw codes); a negative rate is not known yet.
  static std::string progress_line(const std::string& block, const RunProgress& p, double rate_hz);
  static constexpr double kPlainInterval_s = 5.0;
  static constexpr double kLostWarning_s = 1.0;
  static constexpr double kRateWarning = 0.9;
  static constexpr const char* kKeysHelp =
      "keys: p pause (re-run the block), a abort the block, q stop the study";

 private:
  void finish_line();

  std::ostream& out_;
  bool in_place_;
  TerminalKeys& keys_;
  std::function<void(stimulus::Presenter&)> after_run_;
  std::string block_;
  bool line_open_ = false;
  double last_plain_s_ = -1e9;
  // The live rate: samples and dropped since the last window start (at least a second ago).
  double window_start_s_ = 0.0;
  std::uint64_t window_count_ = 0;
  double rate_hz_ = -1.0;  // not measured yet
  bool lost_warned_ = false, rate_warned_ = false;
};

}  // namespace chaserig::experiments
