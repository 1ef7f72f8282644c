// The chaserig program as a user meets it: bad input gives one clear line, a non-zero exit and
// no crash; good input records a session.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "fitting/core/json_file.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

using testing_support::run_command;

using testing_support::kExe;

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

// The marker-system drivers' failures through the program: the message names what and where,
// and the exit says whose fault (3 input, 4 device).
TEST(Cli, MarkerSystemFailuresGiveOneClearError) {
  testing_support::TempDir dir("cli_markers");
  const std::string out = " --out " + dir.path().string() + " --subject 1 --session 1";
  expect_error("run --device 'natnet:?server=127.0.0.1&command_port=9&body=x&timeout=0.3'" + out, 4,
               "127.0.0.1:9");
  // A device that never started leaves nothing: the same session can be tried again.
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sub-1")) << "session files left behind";
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sourcedata")) << "raw capture left behind";
  EXPECT_EQ(read_text_file(dir.path() / "participants.tsv"), "participant_id\n");
  expect_error("run --device 'natnet:?server=motive&body=x'" + out, 3,
               "server 'motive' is not an IPv4 address");
  expect_error("run --device 'hid:?path=/dev/hidraw-chaserig-none'" + out, 4,
               "/dev/hidraw-chaserig-none");
  expect_error("run --device hid:zz:1" + out, 3, "hid:zz:1");
  const auto bad = dir.path() / "bad.hid";
  std::ofstream(bad) << "N: pen\nR: 3 05 0d\nE: one 3 01 02 03\n";
  expect_error("run --device replay:" + bad.string() + out, 3, "bad.hid:");
  // A mouse recorded by hid-recorder: refused for having no absolute position.
  const auto mouse_json =
      read_json_file(std::string(CHASERIG_SHARED_DATA) + "/real/hid/mouse-mi-wireless.json");
  const std::string hex = mouse_json.at("rdesc").get<std::string>();
  const auto mouse = dir.path() / "mouse.hid";
  std::ofstream(mouse) << "N: MI Wireless Mouse\nI: 3 2717 003b\nR: " << (hex.size() + 1) / 3 << " "
                       << hex << "\n";
  expect_error("run --device replay:" + mouse.string() + out, 3, "no absolute position");
  const auto pcap = dir.path() / "bad.pcap";
  std::ofstream(pcap, std::ios::binary) << std::string("\xd4\xc3\xb2\xa1", 4) << "garbage";
  expect_error("run --device replay:" + pcap.string() + out, 3, "bad.pcap");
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
  EXPECT_NE(r.output.find("natnet:"), std::string::npos);
  EXPECT_NE(r.output.find("hid:"), std::string::npos);
  // Present devices, whatever this machine has: the USB section is always there.
  EXPECT_NE(r.output.find("USB devices present:"), std::string::npos) << r.output;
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
