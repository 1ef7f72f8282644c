// The chaserig program as a user meets it: bad input gives one clear line, a non-zero exit and
// no crash; good input records a session.
#include <gtest/gtest.h>

#include <cstdint>

#include "fitting/core/json_file.hpp"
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

// The seed printed in a run's summary, "seed      N ...".
std::string printed_seed(const std::string& output) {
  const auto at = output.find("seed      ");
  if (at == std::string::npos) return "";
  const auto begin = at + 10;
  return output.substr(begin, output.find_first_not_of("0123456789", begin) - begin);
}

TEST(Cli, WithoutASeedEachSessionDrawsItsOwnAndRecordsIt) {
  testing_support::TempDir dir("cli_seed");
  const std::string base = kExe + " run --device sim: --jumps 5 --out " + dir.path().string();
  const auto a = run_command(base + " --subject 1 --session 1");
  const auto b = run_command(base + " --subject 2 --session 1");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string seed_a = printed_seed(a.output), seed_b = printed_seed(b.output);
  ASSERT_FALSE(seed_a.empty()) << a.output;
  EXPECT_NE(seed_a, seed_b);
  EXPECT_NE(a.output.find("--seed " + seed_a + " repeats this run"), std::string::npos) << a.output;
  const auto sidecar = chaserig::read_json_file(
      dir.path() / "sub-1/ses-1/motion/sub-1_ses-1_task-chase_events.json");
  EXPECT_EQ(std::to_string(sidecar["ChaseRig"]["Seed"].get<std::uint64_t>()), seed_a);
  const auto events = [&](const std::string& sub) {
    return chaserig::read_text_file(dir.path() / ("sub-" + sub) / "ses-1" / "motion" /
                                       ("sub-" + sub + "_ses-1_task-chase_events.tsv"));
  };
  EXPECT_NE(events("1"), events("2"));
  // A given seed is printed without the advice, and repeats the targets.
  const auto c = run_command(base + " --subject 3 --session 1 --seed " + seed_a);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(printed_seed(c.output), seed_a);
  EXPECT_EQ(c.output.find("repeats this run"), std::string::npos) << c.output;
  EXPECT_EQ(events("3"), events("1"));
}

TEST(Cli, CharacterWithoutADisplayDoesNotSuggestAnOptionItLacks) {
  const auto r = run_command("env -u DISPLAY " + kExe + " character --duration 1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("--presenter"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace chaserig
