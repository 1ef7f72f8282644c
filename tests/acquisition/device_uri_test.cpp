// Device URIs, declared options and the registry: parsing, percent-encoding, typed options, and
// one clear error per mistake.
#include "acquisition/device_uri.hpp"

#include <gtest/gtest.h>

#include "acquisition/clock.hpp"
#include "acquisition/device_options.hpp"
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

const std::vector<DeviceOption> kDeclared = {
    number_option("x", 2.5, 0, 10, "mm", "a length"),
    integer_option("n", 1, 0, 10, "a count"),
    choice_option("pace", {"asap", "realtime"}, "how fast"),
    text_option("file", "", "a path"),
};

TEST(DeviceUri, ParsesSchemePathAndOptions) {
  const auto u = DeviceUri::parse("replay:/data/a_motion.tsv?pace=realtime&x=1.5");
  EXPECT_EQ(u.scheme(), "replay");
  EXPECT_EQ(u.path(), "/data/a_motion.tsv");
  const DeviceOptions o(u, kDeclared);
  EXPECT_EQ(o.text("pace"), "realtime");
  EXPECT_DOUBLE_EQ(o.number("x"), 1.5);
  EXPECT_EQ(o.integer("n"), 1);  // the declared default
  EXPECT_FALSE(o.given("n"));
  const auto s = DeviceUri::parse("sim:");
  EXPECT_EQ(s.scheme(), "sim");
  EXPECT_TRUE(s.path().empty());
}

TEST(DeviceUri, PercentEncodedPathsAndValues) {
  // A path with a space, a question mark and an ampersand, as a user's folders may have.
  const auto u = DeviceUri::parse("replay:/data/my%20study%3F/a%26b_motion.tsv?file=x%3Dy%25");
  EXPECT_EQ(u.path(), "/data/my study?/a&b_motion.tsv");
  EXPECT_EQ(u.value("file"), "x=y%");
  EXPECT_NE(error_of([] { DeviceUri::parse("replay:/a%2"); }).find("percent escape"),
            std::string::npos);
  EXPECT_NE(error_of([] { DeviceUri::parse("replay:/a%zz"); }).find("percent escape"),
            std::string::npos);
}

TEST(DeviceUri, MalformedInputNamesTheProblem) {
  EXPECT_NE(error_of([] { DeviceUri::parse("nocolon"); }).find("SCHEME"), std::string::npos);
  EXPECT_NE(error_of([] { DeviceUri::parse("sim:?rate"); }).find("key=value"), std::string::npos);
  EXPECT_NE(error_of([] { DeviceUri::parse("sim:?a=1&a=2"); }).find("twice"), std::string::npos);
  auto options = [](const std::string& text) { DeviceOptions(DeviceUri::parse(text), kDeclared); };
  EXPECT_NE(error_of([&] { options("sim:?x=fast"); }).find("'x' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { options("sim:?n=3.5"); }).find("integer"), std::string::npos);
  const std::string range = error_of([&] { options("sim:?x=99"); });
  EXPECT_NE(range.find("outside [0, 10] mm"), std::string::npos) << range;
  EXPECT_NE(error_of([&] { options("sim:?pace=slow"); }).find("one of asap, realtime"),
            std::string::npos);
  EXPECT_NE(error_of([&] { options("sim:?k=1"); }).find("unknown option 'k'"), std::string::npos);
}

TEST(DeviceOptions, DescribedFromTheSameDeclaration) {
  EXPECT_EQ(describe(kDeclared[0]), "x: number, mm, 0 to 10, default 2.5. a length");
  EXPECT_EQ(describe(kDeclared[2]), "pace: asap, realtime, default asap. how fast");
  // Every built-in option describes itself and a URI with its default value parses.
  for (const auto& scheme : builtin_schemes()) {
    for (const auto& o : scheme.options) {
      EXPECT_FALSE(describe(o).empty());
      if (o.fallback && !o.fallback->empty() && o.default_note.empty()) {
        const std::string uri = scheme.scheme + ":?" + o.name + "=" + *o.fallback;
        EXPECT_NO_THROW(DeviceOptions(DeviceUri::parse(uri), scheme.options)) << uri;
      }
    }
  }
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
