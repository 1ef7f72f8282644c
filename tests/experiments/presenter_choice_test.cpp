// The shared window flags: fullscreen on monitor 0 unless --windowed, --monitor N, the two
// exclusive, and an explicit one making auto a window.
#include "experiments/presenter_choice.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace chaserig::experiments {
namespace {

PresenterOptions parse(std::vector<std::string> args) {
  CLI::App app;
  PresenterOptions o;
  add_presenter_options(&app, o);
  std::reverse(args.begin(), args.end());  // CLI11 takes the last element first
  app.parse(args);
  return o;
}

TEST(PresenterChoice, FullscreenOnThePrimaryMonitorByDefault) {
  const PresenterOptions o = parse({});
  EXPECT_EQ(o.monitor_index(), 0);
  EXPECT_EQ(o.choice(), PresenterChoice::Auto) << "no display: headless, as before";
}

TEST(PresenterChoice, MonitorAndWindowedAskForAWindow) {
  PresenterOptions o = parse({"--monitor", "2"});
  EXPECT_EQ(o.monitor_index(), 2);
  EXPECT_EQ(o.choice(), PresenterChoice::Window);
  o = parse({"--windowed"});
  EXPECT_EQ(o.monitor_index(), std::nullopt);
  EXPECT_EQ(o.choice(), PresenterChoice::Window);
  o = parse({"--presenter", "headless", "--windowed"});
  EXPECT_EQ(o.choice(), PresenterChoice::Headless);
}

TEST(PresenterChoice, MonitorAndWindowedExcludeEachOther) {
  EXPECT_THROW(parse({"--monitor", "1", "--windowed"}), CLI::ExcludesError);
  EXPECT_THROW(parse({"--monitor", "64"}), CLI::ValidationError);
}

}  // namespace
}  // namespace chaserig::experiments
