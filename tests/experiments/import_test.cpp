// `chaserig import csv` on the real li-square tracker recordings and on malformed files.
#include <gtest/gtest.h>

#include <fstream>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

using testing_support::run_command;
namespace fs = std::filesystem;

using testing_support::kExe;
const fs::path kLiSquare = fs::path(CHASERIG_SHARED_DATA) / "real" / "li-square";

TEST(ImportCsv, RealTrackerRecordingBecomesASession) {
  testing_support::TempDir dir("import_real");
  const auto r =
      run_command(kExe + " import csv " + (kLiSquare / "li_square_left_10_16.csv").string() +
                  " --time-col 8 --pos-cols 2,3,4 --pos-unit cm --out " + dir.path().string() +
                  " --subject li --session a");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rec = acquisition::read_motion(
      dir.path() / "sub-li/ses-a/motion/sub-li_ses-a_task-chase_tracksys-imported_motion.tsv");
  ASSERT_EQ(rec.latency_s.size(), 633u);
  EXPECT_EQ(rec.latency_s[0], 0.0);
  EXPECT_NEAR(rec.finger_m[0][0], 0.30235247, 1e-7);  // 30.235247 cm
  EXPECT_NEAR(rec.latency_s.back(), 5516.4439 - 5513.8121, 1e-4);
  // Its times are on a millisecond clock, steps of 4 and 5 ms: the rate is their mean, 240 Hz,
  // not the 4 ms median's 250 Hz.
  EXPECT_NEAR(rec.sidecar["SamplingFrequency"].get<double>(), 240.0, 1.0);
}

TEST(ImportCsv, BadFilesGiveFileAndLine) {
  testing_support::TempDir dir("import_bad");
  const fs::path f = dir.path() / "x.csv";
  auto import = [&](const std::string& text, const std::string& extra = "") {
    std::ofstream(f) << text;
    static int n = 0;
    return run_command(kExe + " import csv " + f.string() + " --time-col 1 --pos-cols 2,3 --out " +
                       dir.path().string() + " --subject a --session s" + std::to_string(++n) +
                       extra);
  };
  auto r = import("t,x,y\n0.0,1,2\n0.1,1,2\n0.05,1,2\n");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("x.csv:4: time goes backwards"), std::string::npos) << r.output;
  r = import("0.0,1,2\n0.1,1\n");
  EXPECT_NE(r.output.find("x.csv:2: has 2 columns"), std::string::npos) << r.output;
  r = import("0.0,1,2\nabc,1,2\n");
  EXPECT_NE(r.output.find("x.csv:2: time column 1 is not a number"), std::string::npos) << r.output;
  r = import("0.0,1,2\n0.004,nan,2\n0.008,1,2\n");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 invalid"), std::string::npos) << r.output;
  r = import("0,1,2\n4,1,2\n8,1,2\n", " --pos-unit mm");
  EXPECT_NE(r.output.find("check --time-unit"), std::string::npos) << r.output;
  r = import("0.0,1,2\n0.1,1,2\n", " --pos-unit km");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(ImportCsv, ImplausibleRatesWarnNamingTheRate) {
  testing_support::TempDir dir("import_rate");
  const fs::path f = dir.path() / "rate.csv";
  auto import = [&](double step_s, const std::string& session) {
    std::ofstream out(f);
    for (int i = 0; i < 10; ++i) out << i * step_s << ",0.1,0.2\n";
    out.close();
    return run_command(kExe + " import csv " + f.string() + " --time-col 1 --pos-cols 2,3 --out " +
                       dir.path().string() + " --subject a --session " + session);
  };
  // A millisecond column at 1 kHz read as seconds: 1 Hz.
  auto r = import(1.0, "s1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sample rate 1 Hz is implausible"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check --time-unit"), std::string::npos) << r.output;
  r = import(0.1, "s2");
  EXPECT_NE(r.output.find("sample rate 10 Hz is implausible"), std::string::npos) << r.output;
  r = import(1e-5, "s3");
  EXPECT_NE(r.output.find("sample rate 100000 Hz is implausible"), std::string::npos) << r.output;
  r = import(0.02, "s4");
  EXPECT_EQ(r.output.find("implausible"), std::string::npos) << r.output;
}

TEST(ImportCsv, HelpNamesThePositionColumnsFormat) {
  const auto r = run_command(kExe + " import csv --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--pos-cols N,N[,N]"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("INT x 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--frame"), std::string::npos) << r.output;
}

TEST(ImportCsv, TheStatedFrameIsRecorded) {
  testing_support::TempDir dir("import_frame");
  const fs::path f = dir.path() / "f.csv";
  std::ofstream(f) << "0,0.1,0.2\n0.01,0.1,0.2\n0.02,0.1,0.2\n";
  ASSERT_EQ(run_command(kExe + " import csv " + f.string() + " --time-col 1 --pos-cols 2,3 --out " +
                        dir.path().string() + " --subject a --session s --frame screen")
                .exit_code,
            0);
  const auto events_json = dir.path() / "sub-a/ses-s/motion/sub-a_ses-s_task-chase_events.json";
  const auto rig = chaserig::read_json_file(events_json)["ChaseRig"];
  EXPECT_NE(rig["Frame"].get<std::string>().find("screen frame"), std::string::npos) << rig;
  EXPECT_EQ(run_command(kExe + " import csv " + f.string() + " --time-col 1 --pos-cols 2,3 --out " +
                        dir.path().string() + " --subject a --session t --frame sideways")
                .exit_code,
            2);
}

}  // namespace
}  // namespace chaserig
