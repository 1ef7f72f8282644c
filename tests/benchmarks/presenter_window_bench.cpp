// Window presenter benchmark (a program printing numbers, run under Xvfb or on a real display):
// CPU time per frame of the presenter loop, then a real-time run's refresh rate and drop count.
//   xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" bench_presenter_window [SECONDS]
// (-noreset: Xvfb otherwise resets as the first window closes and refuses the next one).
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>

#include "acquisition/clock.hpp"
#include "stimulus/window_display.hpp"
#include "stimulus/window_presenter.hpp"

namespace {

using namespace chaserig;

double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

std::unique_ptr<stimulus::WindowPresenter> make(std::optional<int> monitor, int w, int h,
                                                acquisition::Clock& clock, double seconds) {
  stimulus::WindowOptions o;
  o.monitor = monitor;
  o.width_px = w;
  o.height_px = h;
  auto window = std::make_unique<stimulus::GlWindow>(o);
  const calibration::DisplayGeometry d = stimulus::window_display(*window, std::nullopt, "");
  stimulus::ScheduleOptions so;
  so.margin_m = 0.03;
  auto schedule = stimulus::generate_schedule(so, d, std::nullopt, seconds);
  stimulus::WindowPresenterOptions po;
  po.intro = false;
  po.photodiode = true;
  return std::make_unique<stimulus::WindowPresenter>(std::move(window), d, schedule, po, clock);
}

// Frames as fast as the machine draws them, on a manual clock stepped 60 Hz.
void cpu_per_frame(const char* name, std::optional<int> monitor, int w, int h) {
  acquisition::ManualClock clock;
  auto p = make(monitor, w, h, clock, 60.0);
  p->run_intro();
  p->start(clock.now());
  constexpr int kFrames = 600;
  const double c0 = cpu_s();
  for (int k = 0; k < kFrames; ++k) {
    p->update(clock.now());
    p->take_onsets();
    clock.advance_by(16'666'667);
  }
  const double per_frame_ms = (cpu_s() - c0) / kFrames * 1e3;
  std::printf("cpu per frame  %-22s %4d x %4d px  %.3f ms (%d frames, Mesa %s)\n", name,
              p->display().width_px, p->display().height_px, per_frame_ms, kFrames,
              "llvmpipe renders on the CPU");
}

void realtime_run(double seconds) {
  acquisition::SteadyClock clock;
  auto p = make(0, 0, 0, clock, seconds);
  p->run_intro();
  const acquisition::TimeNs t0 = clock.now();
  p->start(t0);
  const double c0 = cpu_s();
  std::size_t onsets = 0;
  while (clock.now() - t0 < acquisition::ns_from_seconds(seconds)) {
    p->update(clock.now());
    onsets += p->take_onsets().size();
  }
  const nlohmann::json f = p->session_facts();
  std::printf(
      "realtime run   fullscreen %.0f s: %lld frames, refresh %.2f Hz, %lld dropped frames "
      "(%lld long intervals), interval mean %.3f ms sd %.3f ms max %.3f ms, %zu targets, "
      "cpu %.1f%%; pacing: %s\n",
      seconds, f["StimulusFrames"].get<long long>(), f["StimulusRefreshRate_Hz"].get<double>(),
      f["StimulusDroppedFrames"].get<long long>(), f["StimulusLongFrameIntervals"].get<long long>(),
      f["StimulusFrameInterval_ms"]["Mean"].get<double>(),
      f["StimulusFrameInterval_ms"]["SD"].get<double>(),
      f["StimulusFrameInterval_ms"]["Max"].get<double>(), onsets, 100.0 * (cpu_s() - c0) / seconds,
      f["FramePacing"].get<std::string>().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  try {
    cpu_per_frame("windowed", std::nullopt, 1280, 720);
    cpu_per_frame("fullscreen monitor 0", 0, 0, 0);
    realtime_run(seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_presenter_window: %s\n", e.what());
    return 1;
  }
  return 0;
}
