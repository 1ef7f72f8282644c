// The chaserig program as a user meets it: bad input gives one clear line, a non-zero exit and
// no crash; good input records a session.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace chaserig {
namespace {

using testing_support::run_command;

const std::string kExe = CHASERIG_EXE;

void expect_error(const std::string& args, int code, const std::string& needle) {
  const auto r = run_command(kExe + " " + args);
  EXPECT_EQ(r.exit_code, code) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("chaserig: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << args << "\n" << r.output;
}

TEST(Cli, BadDevicesAndOptionsGiveOneClearError) {
  testing_support::TempDir dir("cli");
  const std::string out = " --out " + dir.path().string() + " --subject 1 --session 1";
  expect_error("run --device warp:x" + out, 3, "unknown scheme 'warp:'");
  expect_error("run --device 'sim:?rate=fast'" + out, 3, "'rate' must be a number");
  expect_error("run --device 'sim:?rat=1'" + out, 3, "unknown option 'rat'");
  expect_error("run --device sim: --duration -3" + out, 2, "--duration");
  expect_error("run --device sim: --duration 3 --jumps 4" + out, 2, "excludes");
  expect_error("run --device sim: --out " + dir.path().string() + " --subject a_b --session 1", 2,
               "--subject: 'a_b' is not a BIDS label");
  expect_error("run --device 'replay:/nope/x_motion.tsv'" + out, 3, "not a session motion file");
  expect_error("frobnicate", 2, "unknown command 'frobnicate'");
}

TEST(Cli, MalformedSessionFileNamesFileAndLine) {
  testing_support::TempDir dir("cli_bad");
  const std::string base = kExe + " run --out " + dir.path().string() + " --subject 1 ";
  ASSERT_EQ(run_command(base + "--session a --device sim: --duration 2").exit_code, 0);
  const auto motion =
      dir.path() / "sub-1/ses-a/motion/sub-1_ses-a_task-chase_tracksys-sim_motion.tsv";
  ASSERT_EQ(run_command("sed -i '3s/.*/0.5\\tbad\\t1\\t2/' " + motion.string()).exit_code, 0);
  expect_error("run --out " + dir.path().string() +
                   " --subject 1 --session b --device replay:" + motion.string(),
               3, "_motion.tsv:3: bad value 'bad'");
}

TEST(Cli, DevicesListsSchemesAndOptions) {
  const auto r = run_command(kExe + " devices");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("sim:"), std::string::npos);
  EXPECT_NE(r.output.find("replay:"), std::string::npos);
  EXPECT_NE(r.output.find("noise_mm"), std::string::npos);
  EXPECT_NE(r.output.find("pace"), std::string::npos);
}

TEST(Cli, DemoRecordsASession) {
  testing_support::TempDir dir("cli_demo");
  const auto r = run_command(kExe + " demo --duration 5 --out " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1200 samples"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "sub-demo/ses-01/motion"));
}

}  // namespace
}  // namespace chaserig
