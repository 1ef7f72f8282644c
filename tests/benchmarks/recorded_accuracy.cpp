// Accuracy of `chaserig fit` on recordings as a user makes them: per condition and seed,
// `chaserig generate` records a simulated subject to motion.tsv, `chaserig fit` fits the file,
// and the fit is scored against the simulator's truth as bench_decompose_accuracy scores its
// in-memory sessions, beside the coverage of the fit's standard errors and the fit's CPU.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fitting/core/json_file.hpp"
#include "fitting/core/statistics.hpp"
#include "fitting/fit_file.hpp"
#include "fitting/model_params.hpp"
#include "tests/fitting/accuracy_conditions.hpp"
#include "tests/fitting/synthetic_chasing.hpp"

namespace {

namespace fs = std::filesystem;
using namespace chaserig::fitting;
using chaserig::read_json_file;
using chaserig::Vec3;

// Runs a command with its output discarded; a failure ends the benchmark, naming the command.
void run(const std::string& command) {
  if (std::system((command + " > /dev/null 2>&1").c_str()) != 0) {
    throw std::runtime_error("failed: " + command);
  }
}

// CPU (user + sys) of the finished child processes so far.
double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  const auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

Vec3 vec3(const nlohmann::json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

struct Truth {
  std::vector<PlannedReach> reaches;
  std::vector<Submovement> submovements;  // the same, for the Cramér-Rao bound
};

// The simulator's truth file (derivatives/chaserig-sim/.../*_truth.json): its "reaches".
Truth read_truth(const fs::path& path) {
  Truth t;
  const nlohmann::json file = read_json_file(path);
  for (const nlohmann::json& r : file.at("reaches")) {
    PlannedReach p;
    p.onset_s = r.at("onset");
    p.duration_s = r.at("duration");
    p.start = vec3(r.at("start"));
    p.displacement = vec3(r.at("displacement"));
    p.corrective = r.at("corrective");
    t.reaches.push_back(p);
    t.submovements.push_back(synthetic::to_submovement(p));
  }
  return t;
}

// The recording's sample times: the first column of motion.tsv.
std::vector<double> sample_times(const fs::path& motion) {
  std::ifstream in(motion);
  std::vector<double> t;
  std::size_t row = 0;
  for (std::string line; std::getline(in, line);) {
    ++row;
    char* end = nullptr;
    t.push_back(std::strtod(line.c_str(), &end));
    if (end == line.c_str()) {
      throw std::runtime_error(motion.string() + ": row " + std::to_string(row) +
                               ": no time in the first column");
    }
  }
  return t;
}

// A positive whole number or a positive number of seconds from the command line, by name.
double positive_arg(const char* text, const char* name) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a positive number, not '" + text +
                                "'");
  }
  return v;
}

// The temporary folder of the generated sessions, removed however the benchmark ends.
struct WorkDir {
  fs::path path;
  WorkDir() {
    std::string name = (fs::temp_directory_path() / "chaserig-recorded-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed in /tmp");
    path = name;
  }
  ~WorkDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
};

double worst(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

int bench(int argc, char** argv) {
  const std::string exe = fs::absolute(argv[1]).string();
  const int seeds = argc > 2 ? static_cast<int>(positive_arg(argv[2], "SEEDS")) : 10;
  const double duration_s = argc > 3 ? positive_arg(argv[3], "DURATION_S") : 60.0;
  const int first_seed = argc > 4 ? static_cast<int>(positive_arg(argv[4], "FIRST_SEED")) : 1;
  const std::string only = argc > 5 ? argv[5] : "";  // conditions whose name contains this
  const WorkDir dir;
  const fs::path& work = dir.path;
  std::printf(
      "%d seeds (from %d) x %.0f s per condition, through chaserig generate and chaserig fit; "
      "submovements >= 1 cm; match = onset within 40 ms\n"
      "worst / median of the per-seed values; se: share of true onsets, durations, amplitudes "
      "within one standard error; ms/s: whole-process CPU of chaserig fit per input second\n",
      seeds, first_seed, duration_s);
  std::printf("%-20s %13s %13s %13s %15s %6s %16s %6s %s\n", "condition", "F1 w/med", "dur w/med",
              "amp w/med", "speed w/med", "CRB", "se on/dur/amp", "ms/s",
              "| seeds short of the floors (which)");
  for (const testing::Condition& c : testing::accuracy_conditions()) {
    if (c.name.find(only) == std::string::npos) continue;
    const fs::path model = work / "model.json";
    chaserig::write_json_atomically(model, model_to_json(c.params));
    std::vector<double> f1, duration, amplitude, speed, ceiling;
    testing::SeCoverage coverage;
    double cpu_s = 0.0;
    int short_count = 0;
    std::string short_seeds;  // which, for a closer look
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      const fs::path ds = work / ("ds" + std::to_string(seed));
      const std::string sub = "sub-r", ses = "ses-" + std::to_string(seed);
      run(exe + " generate --model " + model.string() + " --seed " + std::to_string(seed) +
          " --duration " + std::to_string(duration_s) + " --rate " + std::to_string(c.rate_hz) +
          " --noise-mm " + std::to_string(c.noise_m * 1e3) + " --out " + ds.string() +
          " --subject r --session " + std::to_string(seed));
      const std::string stem = sub + "_" + ses + "_task-chase";
      const fs::path motion = ds / sub / ses / "motion" / (stem + "_tracksys-sim_motion.tsv");
      const fs::path fit_json = ds / "fit.json";
      const double before = children_cpu_s();
      run(exe + " fit " + motion.string() + " --out " + fit_json.string());
      cpu_s += children_cpu_s() - before;
      const Truth truth =
          read_truth(ds / "derivatives/chaserig-sim" / sub / ses / (stem + "_truth.json"));
      const std::vector<Submovement> fit =
          session_from_fit_json(read_json_file(fit_json), fit_json.string()).submovements;
      testing::ScoreOptions so;
      so.begin_s = 0.5;
      so.end_s = duration_s - 1.6;
      testing::ScoreTally one;
      testing::score(truth.reaches, fit, sample_times(motion), so, one);
      f1.push_back(one.f1());
      duration.push_back(testing::ScoreTally::r2(one.duration));
      amplitude.push_back(testing::ScoreTally::r2(one.amplitude));
      speed.push_back(testing::ScoreTally::r2(one.speed));
      ceiling.push_back(
          testing::duration_r2_ceiling(truth.submovements, duration_s, c.rate_hz, c.noise_m, so));
      if (testing::short_of_floors(one, ceiling.back(), c.noise_m)) {
        ++short_count;
        short_seeds += ' ';
        short_seeds += std::to_string(seed);
      }
      coverage.add(truth.reaches, fit, so);
      fs::remove_all(ds);
    }
    using chaserig::median;
    std::printf(
        "%-20s %6.3f/%6.3f %6.3f/%6.3f %6.3f/%6.3f %7.4f/%7.4f %6.3f %4.2f/%4.2f/%4.2f %6.3f | "
        "%d%s%s%s\n",
        c.name.c_str(), worst(f1), median(f1), worst(duration), median(duration), worst(amplitude),
        median(amplitude), worst(speed), median(speed), median(ceiling),
        coverage.share(coverage.onset), coverage.share(coverage.duration),
        coverage.share(coverage.amplitude), 1e3 * cpu_s / (seeds * duration_s), short_count,
        short_seeds.empty() ? "" : " (seeds", short_seeds.c_str(), short_seeds.empty() ? "" : ")");
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_recorded_accuracy CHASERIG_EXE [SEEDS] [DURATION_S] [FIRST_SEED] "
                 "[FILTER]\n");
    return 2;
  }
  try {
    return bench(argc, argv);
  } catch (const std::exception& e) {  // a bad argument, an unreadable truth or fit file
    std::fprintf(stderr, "bench_recorded_accuracy: %s\n", e.what());
    return 1;
  }
}
