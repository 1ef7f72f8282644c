// Protocol files: every key the issue names read as it says, and each bad input (unknown key,
// bad value, missing device, unreadable calibration) refused with file, line and key before
// anything is recorded.
#include "experiments/protocol.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "fitting/core/errors.hpp"
#include "test_support.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const fs::path& file) {
  try {
    load_protocol(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Protocol, ReadsEveryKey) {
  testing_support::TempDir dir("protocol_keys");
  write(dir.path(), "display.json",
        R"({"width_px": 1920, "height_px": 1080, "width_m": 0.5, "height_m": 0.3})");
  const auto file = write(dir.path(), "p.toml", R"(device = "sim:"
display = "display.json"
[[block]]
name = "warm"
practice = true
jumps = 5
seed = 9
min_interval_s = 0.2
max_interval_s = 0.9
margin_mm = 30
target_mm = 15
schedule = "random"
instructions = "Go"
[[block]]
name = "pause"
kind = "break"
message = "Rest"
min_s = 2.5
[[block]]
name = "main"
duration_s = 30
)");
  const Protocol p = load_protocol(file);
  EXPECT_EQ(p.device, "sim:");
  ASSERT_TRUE(p.display);
  EXPECT_EQ(*p.display, dir.path() / "display.json");
  ASSERT_EQ(p.blocks.size(), 3u);
  const auto& b = p.blocks[0];
  EXPECT_EQ(b.name, "warm");
  EXPECT_TRUE(b.practice);
  EXPECT_EQ(b.jumps, 5);
  EXPECT_EQ(b.seed, 9u);
  EXPECT_EQ(b.min_interval_s, 0.2);
  EXPECT_EQ(b.max_interval_s, 0.9);
  EXPECT_EQ(b.margin_mm, 30.0);
  EXPECT_EQ(b.target_mm, 15.0);
  EXPECT_EQ(b.instructions, "Go");
  EXPECT_EQ(b.line, 3);
  EXPECT_EQ(p.blocks[1].kind, BlockKind::Break);
  EXPECT_EQ(p.blocks[1].message, "Rest");
  EXPECT_EQ(p.blocks[1].min_s, 2.5);
  EXPECT_EQ(p.blocks[2].duration_s, 30.0);
  EXPECT_FALSE(p.blocks[2].seed);
  // The resolved copy reads back to the same protocol.
  const auto again = write(dir.path(), "again.toml", resolved_protocol_toml(p));
  const Protocol q = load_protocol(again);
  EXPECT_EQ(q.blocks.size(), 3u);
  EXPECT_EQ(q.blocks[0].seed, 9u);
  EXPECT_EQ(q.display, p.display);
  EXPECT_EQ(q.blocks[1].min_s, 2.5);
}

TEST(Protocol, RefusesBadInputNamingFileLineAndKey) {
  testing_support::TempDir dir("protocol_bad");
  write(dir.path(), "broken_calib.json", "{ not json");
  const struct {
    const char* text;
    const char* expected;  // after "FILE:"
  } cases[] = {
      {"device = \"sim:\"\n[[block]]\nname = \"a\"\nduraton_s = 5\n",
       ":4: key 'block[1].duraton_s': unknown key"},
      {"device = \"sim:\"\n[[block]]\nduration_s = -5\n",
       ":3: key 'block[1].duration_s': must be over 0"},
      {"[[block]]\nduration_s = 5\n", ":1: key 'device': missing"},
      {"device = \"sim:\"\ncalibration = \"broken_calib.json\"\n[[block]]\nduration_s = 5\n",
       ":2: key 'calibration': "},
      {"device = \"sim:\"\ncalibration = \"absent.json\"\n[[block]]\nduration_s = 5\n",
       ":2: key 'calibration': "},
      {"device = \"nosuch:\"\n[[block]]\nduration_s = 5\n", ":1: key 'device': "},
      {"device = \"sim:\"\n[[block]]\nkind = \"rest\"\n", ":3: key 'block[1].kind': must be"},
      {"device = \"sim:\"\n[[block]]\nschedule = \"often\"\n",
       ":3: key 'block[1].schedule': must be"},
      {"device = \"sim:\"\n[[block]]\nkind = \"break\"\nmin_s = 3\njumps = 4\n",
       ":5: key 'block[1].jumps': unknown key"},
      {"device = \"sim:\"\n[[block]]\njumps = 2.5\n", ":3: key 'block[1].jumps': must be a whole"},
      {"device = \"sim:\"\n[[block]]\nmin_interval_s = 1\nmax_interval_s = 0.5\n",
       ":4: key 'block[1].max_interval_s'"},
      {"device = \"sim:\"\nspeed = 3\n[[block]]\njumps = 2\n", ":2: key 'speed': unknown key"},
      {"device = \"sim:\"\n[[block]]\nname = \"a\"\n[[block]]\nname = \"a\"\n",
       ":4: key 'block[2].name': 'a' is used twice"},
      {"device = \"sim:\"\n[[block]]\nkind = \"break\"\n", ":1: key 'block': no task block"},
      {"device = \"sim:\"\n[[block]\n", ":2: "},
  };
  for (const auto& c : cases) {
    const auto file = write(dir.path(), "bad.toml", c.text);
    const std::string msg = error_of(file);
    EXPECT_EQ(msg.rfind(file.string() + c.expected, 0), 0u) << c.text << "\n-> " << msg;
  }
}

}  // namespace
}  // namespace chaserig::experiments
