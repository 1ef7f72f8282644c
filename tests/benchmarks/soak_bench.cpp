// Soak: a simulated session at 1 kHz for an hour of rig time (as fast as the machine goes),
// reporting dropped samples, peak memory after a 6-minute and after the 1-hour session (the
// growth is what a longer session costs), and write throughput.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "experiments/session_runner.hpp"

namespace {

long peak_rss_kib() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const double hour_s = argc > 1 ? std::atof(argv[1]) : 3600.0;
  const fs::path dir = fs::temp_directory_path() / ("chaserig_soak_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::printf("%-10s %12s %10s %12s %14s %14s\n", "session_s", "samples", "dropped", "peak_rss_MiB",
              "MB_written", "MB_per_s_wall");
  for (double seconds : {hour_s / 10.0, hour_s}) {
    chaserig::experiments::RunRequest r;
    r.device_uri = "sim:?rate=1000&noise_mm=0.5";
    r.dataset = dir;
    r.session = seconds < hour_s ? "short" : "long";
    r.duration_s = seconds;
    const auto start = std::chrono::steady_clock::now();
    const auto result = chaserig::experiments::run_session(r);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double mb = static_cast<double>(fs::file_size(result.paths.motion_tsv())) / 1e6;
    std::printf("%-10.0f %12llu %10llu %12.1f %14.1f %14.1f\n", seconds,
                static_cast<unsigned long long>(result.totals.samples),
                static_cast<unsigned long long>(result.totals.dropped),
                static_cast<double>(peak_rss_kib()) / 1024.0, mb, mb / wall);
  }
  fs::remove_all(dir);
  return 0;
}
