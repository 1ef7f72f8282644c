// `chaserig export`: the C3D read back field by field against C3D.org's specification, the BVH
// loaded by three.js's BVHLoader with its fingertip on the session's path, the CSV, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "acquisition/dataset/session_reader.hpp"
#include "c3d_reader.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing_support::run_command;

using testing_support::kExe;

std::string three_dir() {
  for (std::string dir : {std::string(CHASERIG_TOOLS), std::string("/opt/chaserig-tools")}) {
    if (!dir.empty() && fs::exists(fs::path(dir) / "node_modules/three/package.json")) {
      return (fs::path(dir) / "node_modules/three").string();
    }
  }
  return {};
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One simulated session for every test here: 240 s (more targets than one C3D parameter
// dimension holds), with marker dropouts so some samples are n/a.
class Export : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing_support::TempDir("export");
    const auto r = run_command(kExe +
                               " run --device 'sim:?dropout=0.002&dropout_ms=30' --seed 9 "
                               "--duration 240 --out " +
                               dir_->path().string() + "/ds --subject 1 --session 01");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path motion() {
    return dir_->path() / "ds/sub-1/ses-01/motion/sub-1_ses-01_task-chase_tracksys-sim_motion.tsv";
  }
  static testing_support::TempDir* dir_;
};
testing_support::TempDir* Export::dir_ = nullptr;

TEST_F(Export, C3dReadsBackFieldByField) {
  const fs::path out = dir_->path() / "s.c3d";
  const auto r = run_command(kExe + " export " + (dir_->path() / "ds/sub-1").string() +
                             " --format c3d --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rec = acquisition::read_motion(motion());
  const auto events = acquisition::read_events(rec.paths.events_tsv());
  ASSERT_GT(events.size(), 255u);              // EVENT continues in TIMES2, LABELS2, ...
  const std::size_t n = rec.latency_s.size();  // sim samples lie on the 240 Hz grid
  const auto f = testing_support::read_c3d(read_bytes(out));

  // Header (words numbered as in the specification).
  EXPECT_EQ(static_cast<unsigned char>(f.bytes[0]), 2);         // parameters start in block 2
  EXPECT_EQ(static_cast<unsigned char>(f.bytes[1]), 0x50);      // the C3D key
  EXPECT_EQ(f.header_words[1], 1);                              // 3-D points
  EXPECT_EQ(f.header_words[2], 0);                              // analog measurements
  EXPECT_EQ(f.header_words[3], 1);                              // first frame
  EXPECT_EQ(static_cast<std::uint16_t>(f.header_words[4]), n);  // last frame
  EXPECT_LT(f.header_scale, 0.0f);                              // float data
  EXPECT_EQ(f.header_words[8], f.at("POINT:DATA_START").int16());
  EXPECT_EQ(f.header_rate, 240.0f);
  EXPECT_EQ(f.header_words[149], 12345);  // 4-character event labels

  // Parameter section.
  EXPECT_EQ(f.processor_type, 84);
  EXPECT_EQ(f.at("POINT:DATA_START").int16(), 2 + f.parameter_blocks);
  EXPECT_EQ(f.at("POINT:USED").int16(), 1);
  EXPECT_EQ(f.at("POINT:FRAMES").type, 2);
  EXPECT_EQ(static_cast<std::uint16_t>(f.at("POINT:FRAMES").int16()), n);
  EXPECT_EQ(f.at("POINT:LABELS").text(0), "FINGERTIP");
  EXPECT_EQ(f.at("POINT:LABELS").dims.size(), 2u);
  EXPECT_FALSE(f.at("POINT:DESCRIPTIONS").text(0).empty());
  EXPECT_EQ(f.at("POINT:UNITS").text(), "mm");
  EXPECT_EQ(f.at("POINT:RATE").real(), 240.0f);
  EXPECT_EQ(f.at("POINT:SCALE").real(), f.header_scale);
  EXPECT_EQ(f.at("ANALOG:USED").int16(), 0);
  const int low = static_cast<std::uint16_t>(f.at("TRIAL:ACTUAL_END_FIELD").int16(0));
  const int high = f.at("TRIAL:ACTUAL_END_FIELD").int16(1);
  EXPECT_EQ(static_cast<std::size_t>(low + 65536 * high), n);
  EXPECT_EQ(f.at("MANUFACTURER:SOFTWARE").text(), "chaserig export");

  // Events: every target onset, in 255-event parameters.
  ASSERT_EQ(f.at("EVENT:USED").int16(), static_cast<int>(events.size()));
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::size_t part = i / 255, j = i % 255;
    const std::string suffix = part == 0 ? "" : std::to_string(part + 1);
    const auto& times = f.at("EVENT:TIMES" + suffix);
    ASSERT_EQ(times.type, 4);
    ASSERT_EQ(times.dims[0], 2);
    EXPECT_NEAR(60.0 * times.real(2 * j) + times.real(2 * j + 1), events[i].onset_s, 1e-5) << i;
    EXPECT_EQ(f.at("EVENT:LABELS" + suffix).text(j), "Target");
    EXPECT_EQ(f.at("EVENT:CONTEXTS" + suffix).text(j), "General");
  }
  EXPECT_EQ(f.at("EVENT:TIMES2").dims[1], static_cast<int>(events.size() - 255));

  // Data: each frame is its sample, in mm; invalid samples have residual -1 and zeros.
  int invalid = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto p = f.point(k, 0, 1);
    if (!rec.valid[k]) {
      ++invalid;
      EXPECT_EQ(p[3], -1.0f) << k;
      EXPECT_EQ(p[0], 0.0f) << k;
      continue;
    }
    EXPECT_GE(p[3], 0.0f) << k;
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(p[a], 1e3 * rec.finger_m[k][a], 1e-3) << k;
  }
  EXPECT_GT(invalid, 0);
  EXPECT_EQ(f.bytes.size() % 512, 0u);
  EXPECT_GE(f.bytes.size(), (f.at("POINT:DATA_START").int16() - 1) * 512 + 16 * n);
}

TEST_F(Export, BvhFingertipFollowsThePathInThreeJs) {
  const std::string three = three_dir();
  ASSERT_FALSE(three.empty()) << "three.js not found: run scripts/setup";
  const fs::path out = dir_->path() / "s.bvh";
  auto r =
      run_command(kExe + " export " + motion().string() + " --format bvh --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(std::string(CHASERIG_NODE) + " " + CHASERIG_BVH_SCRIPT + " " + three + " " +
                  out.string() + " " + motion().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max_error_mm"), std::string::npos) << r.output;

  // Other lengths and shoulder: still on the path; a shoulder out of reach is refused.
  r = run_command(kExe + " export " + motion().string() + " --format bvh --out " + out.string() +
                  " --shoulder-mm 300,100,400 --upper-arm-mm 350 --forearm-mm 300 --hand-mm 200");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(std::string(CHASERIG_NODE) + " " + CHASERIG_BVH_SCRIPT + " " + three + " " +
                  out.string() + " " + motion().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto before = read_bytes(out);
  r = run_command(kExe + " export " + motion().string() + " --format bvh --out " + out.string() +
                  " --shoulder-mm 0,0,3000");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("outside the arm's reach"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(out), before);  // the old file is untouched
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST_F(Export, CsvHasAHeaderWithUnitsAndEverySample) {
  const fs::path out = dir_->path() / "s.csv";
  const auto r =
      run_command(kExe + " export " + motion().string() + " --format csv --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,finger_x_m,finger_y_m,finger_z_m,valid");
  const auto rec = acquisition::read_motion(motion());
  std::size_t rows = 0, invalid = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.ends_with(",,,,0")) ++invalid;
  }
  EXPECT_EQ(rows, rec.latency_s.size());
  EXPECT_GT(invalid, 0u);
}

TEST_F(Export, BadInputIsOneClearErrorAndNothingWritten) {
  const fs::path out = dir_->path() / "bad.c3d";
  auto r = run_command(kExe + " export " + dir_->path().string() + "/nothing --format c3d --out " +
                       out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("nothing: no such file"), std::string::npos) << r.output;
  // A session whose sidecar lost its rate.
  const fs::path copy = dir_->path() / "copy";
  fs::copy(dir_->path() / "ds", copy, fs::copy_options::recursive);
  const fs::path sidecar =
      copy / "sub-1/ses-01/motion/sub-1_ses-01_task-chase_tracksys-sim_motion.json";
  auto j = read_json_file(sidecar);
  j.erase("SamplingFrequency");
  write_json_atomically(sidecar, j);
  r = run_command(kExe + " export " + (copy / "sub-1").string() + " --format c3d --out " +
                  out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(sidecar.string() + ": SamplingFrequency"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // --rate stands in for it.
  r = run_command(kExe + " export " + (copy / "sub-1").string() +
                  " --format c3d --rate 240 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace chaserig
