// Device URIs and the registry: parsing, typed options, and one clear error per mistake.
#include "acquisition/device_uri.hpp"

#include <gtest/gtest.h>

#include "acquisition/clock.hpp"
#include "acquisition/registry.hpp"

namespace chaserig::acquisition {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(DeviceUri, ParsesSchemePathAndOptions) {
  const auto u = DeviceUri::parse("replay:/data/a_motion.tsv?pace=realtime&x=1.5");
  EXPECT_EQ(u.scheme(), "replay");
  EXPECT_EQ(u.path(), "/data/a_motion.tsv");
  EXPECT_EQ(u.get_choice("pace", {"asap", "realtime"}), "realtime");
  EXPECT_DOUBLE_EQ(u.get_double("x", 0, 0, 10), 1.5);
  EXPECT_DOUBLE_EQ(u.get_double("y", 2.5, 0, 10), 2.5);
  const auto s = DeviceUri::parse("sim:");
  EXPECT_EQ(s.scheme(), "sim");
  EXPECT_TRUE(s.path().empty());
}

TEST(DeviceUri, MalformedInputNamesTheProblem) {
  EXPECT_NE(error_of([] { DeviceUri::parse("nocolon"); }).find("SCHEME"), std::string::npos);
  EXPECT_NE(error_of([] { DeviceUri::parse("sim:?rate"); }).find("key=value"), std::string::npos);
  EXPECT_NE(error_of([] { DeviceUri::parse("sim:?a=1&a=2"); }).find("twice"), std::string::npos);
  const auto u = DeviceUri::parse("sim:?rate=fast&n=3.5&k=99");
  EXPECT_NE(error_of([&] { u.get_double("rate", 1, 0, 10); }).find("'rate' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { u.get_int("n", 1, 0, 10); }).find("integer"), std::string::npos);
  EXPECT_NE(error_of([&] { u.get_int("k", 1, 0, 10); }).find("outside"), std::string::npos);
  EXPECT_NE(error_of([&] {
              u.check_known({"rate", "n"});
            }).find("unknown option 'k'"),
            std::string::npos);
}

TEST(Registry, ListsBuiltinsAndRejectsUnknownSchemes) {
  std::vector<std::string> names;
  for (const auto& s : builtin_schemes()) names.push_back(s.scheme);
  EXPECT_NE(std::find(names.begin(), names.end(), "sim"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "replay"), names.end());
  ManualClock clock;
  SourceContext ctx;
  ctx.clock = &clock;
  const std::string err = error_of([&] { open_source("warp:drive", ctx); });
  EXPECT_NE(err.find("unknown scheme 'warp:'"), std::string::npos) << err;
  EXPECT_NE(error_of([&] { open_source("sim:?speed=3", ctx); }).find("unknown option 'speed'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { open_source("replay:?pace=slow", ctx); }).find("pace"),
            std::string::npos);
}

}  // namespace
}  // namespace chaserig::acquisition
