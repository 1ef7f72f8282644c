// Real tracker recordings (li-square: a person drawing squares at ~250 Hz, positions in cm):
// irregular, noisy data must go through preprocessing and both methods with sane results.
#include <gtest/gtest.h>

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
    // vector fit ends at 1.1e-4..3.3e-3 (RMS error 1-6% of the peak speed), the paper's below,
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
