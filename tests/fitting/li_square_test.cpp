// Real tracker recordings (li-square: a person drawing squares at ~250 Hz, positions in cm):
// irregular, noisy data must go through preprocessing and both methods with sane results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fitting/decompose.hpp"

namespace chaserig::fitting {
namespace {

// Columns 2-4 are x, y, z in centimetres and column 8 the time in seconds (see the README).
RawTrajectory read_li_square(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  RawTrajectory r;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::vector<double> v;
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    if (v.size() < 8) throw std::runtime_error(path.string() + ": short line");
    r.t_s.push_back(v[7]);
    r.position_m.push_back({v[1] / 100.0, v[2] / 100.0, v[3] / 100.0});
  }
  return r;
}

// The movement's extent: the largest distance between two low-passed positions of a segment
// (the README's "0.6 m movement").
double extent_m(const Decomposition& d) {
  double extent = 0.0;
  for (const Segment& s : d.segments) {
    for (std::size_t i = 0; i < s.size(); i += 4) {
      for (std::size_t j = i + 4; j < s.size(); j += 4) {
        extent = std::max(extent, norm(s.filtered_position_m[i] - s.filtered_position_m[j]));
      }
    }
  }
  return extent;
}

double path_m(const Decomposition& d) {
  double path = 0.0;
  for (const Segment& s : d.segments) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      path += norm(s.filtered_position_m[i] - s.filtered_position_m[i - 1]);
    }
  }
  return path;
}

// All 20 recordings: no submovement is larger than the whole movement, and pulses that cancel
// each other add less than the path again.
TEST(LiSquareAll, NoSubmovementLargerThanTheMovement) {
  const auto folder = std::filesystem::path(CHASERIG_SHARED_DATA) / "real/li-square";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 20u);
  int oversized = 0;
  for (const auto& f : files) {
    const Decomposition d = decompose(read_li_square(f));
    const double extent = extent_m(d), path = path_m(d);
    double largest = 0.0, sum = 0.0;
    for (const Submovement& m : d.submovements) {
      largest = std::max(largest, m.amplitude_m);
      sum += m.amplitude_m;
    }
    oversized += largest > extent ? 1 : 0;
    std::printf("%-28s n %2zu extent %.3f path %.3f largest %.3f sum/path %.2f E %.1e\n",
                f.filename().c_str(), d.submovements.size(), extent, path, largest, sum / path,
                d.e_normalized);
    EXPECT_LE(largest, extent) << f.filename();
    // Pulses that cancel add to the sum of amplitudes beyond the path; bounded each by the
    // movement, they add at most 0.81 of the path on these files (3.34 before the bound).
    EXPECT_LE(sum, 2.0 * path) << f.filename();
    EXPECT_LE(d.e_normalized, 0.01) << f.filename();
  }
  std::printf("%d of %zu fits hold a submovement larger than the movement\n", oversized,
              files.size());
}

class LiSquare : public ::testing::TestWithParam<std::string> {};

TEST_P(LiSquare, FitsBelowTheThresholdWithPlausibleSubmovements) {
  const RawTrajectory raw =
      read_li_square(std::filesystem::path(CHASERIG_SHARED_DATA) / "real/li-square" / GetParam());
  const double length_s = raw.t_s.back() - raw.t_s.front();
  for (Method method : {Method::Vector, Method::Paper}) {
    DecomposeOptions o;
    o.method = method;
    const Decomposition d = decompose(raw, o);
    // A drawing hand is not an exact sum of minimum-jerk pulses: on all 20 recordings the
    // vector fit ends at 1.2e-4..5.0e-3 (RMS error 1-6% of the peak speed), the paper's below,
    // under the default threshold. (Each file is ~2 s of rest, then one fast stroke.)
    EXPECT_LE(d.e_normalized, o.threshold) << method_name(method);
    // Submovements, not one per sample and not one per trial.
    EXPECT_GE(d.submovements.size(), 2u) << method_name(method);
    EXPECT_LE(static_cast<double>(d.submovements.size()), 12.0 * length_s) << method_name(method);
    for (const Submovement& m : d.submovements) {
      EXPECT_GE(m.duration_s, o.min_duration_s);
      EXPECT_LE(m.duration_s, o.max_duration_s);
      EXPECT_LT(m.amplitude_m, 1.0) << method_name(method) << " at " << m.onset_s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Recordings, LiSquare,
                         ::testing::Values("li_square_left_10_16.csv", "li_square_left_1_11.csv",
                                           "li_square_right_1_22.csv", "li_square_right_2_2.csv"),
                         [](const auto& param_info) {
                           std::string name =
                               param_info.param.substr(10, param_info.param.size() - 14);
                           for (char& c : name) c = c == '_' ? 'x' : c;
                           return name;
                         });

}  // namespace
}  // namespace chaserig::fitting
