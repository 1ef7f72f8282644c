// Point calibration in the stimulus window under Xvfb: a simulated fingertip captured on each
// target shown by the window, and the operator's Space (skip) and Esc (cancel).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "acquisition/registry.hpp"
#include "experiments/point_capture.hpp"
#include "stimulus/window_display.hpp"

namespace chaserig::experiments {
namespace {

namespace fs = std::filesystem;

const calibration::DisplayGeometry kDisplay{640, 360, 0.40, 0.225};

struct WindowRig {
  acquisition::SteadyClock clock;
  std::unique_ptr<WindowPointScreen> screen;
  std::unique_ptr<acquisition::Source> source;
  std::unique_ptr<acquisition::Pipeline> pipeline;  // threaded, as a live window run reads

  WindowRig() {
    auto window =
        std::make_unique<stimulus::GlWindow>(stimulus::window_options_for(std::nullopt, kDisplay));
    screen = std::make_unique<WindowPointScreen>(std::move(window), kDisplay, clock);
    const fs::path model = fs::temp_directory_path() / "chaserig_window_calibration_model.json";
    // A subject who reaches each target exactly: where the hand is held does not depend on how
    // the steady clock and the window's frames interleave on a loaded machine.
    std::ofstream(model) << R"({"eps_target": {"h": 0, "c": 0, "d": 0.05}, "eps_reach": 0, )"
                         << R"("correction_threshold": 0.002})";
    acquisition::SourceContext ctx;
    ctx.clock = &clock;
    ctx.targets = screen.get();
    ctx.rest_position_m = {0.2, 0.1125, 0.0};
    source = acquisition::open_source("sim:?hover_mm=0&noise_mm=0.2&model=" + model.string(), ctx);
    pipeline =
        std::make_unique<acquisition::Pipeline>(*source, clock, acquisition::PipelineOptions{});
    pipeline->start();
  }
};

void press(WindowPointScreen& screen, stimulus::Key key) {
  stimulus::InputEvent e;
  e.kind = stimulus::InputEvent::Kind::Key;
  e.key = key;
  screen.window().inject(e);
}

TEST(WindowPointCalibration, CapturesTheFingertipOnEachShownTarget) {
  WindowRig rig;
  const std::vector<std::array<double, 2>> targets = {{0.05, 0.17}, {0.35, 0.17}, {0.2, 0.05}};
  PointCaptureOptions options;
  options.still.window_s = 0.2;
  std::ostringstream log;
  const PointCapture c =
      capture_points(*rig.pipeline, rig.clock, *rig.screen, targets, options, log);
  ASSERT_EQ(c.pairs.size(), 3u) << log.str();
  EXPECT_TRUE(c.skipped.empty());
  for (size_t i = 0; i < 3; ++i) {
    // The simulator's tracker is the screen frame here: held points lie on the targets.
    EXPECT_NEAR(c.pairs[i].capture_m[0], targets[i][0], 0.004) << i;
    EXPECT_NEAR(c.pairs[i].capture_m[1], targets[i][1], 0.004) << i;
    EXPECT_EQ(c.pairs[i].screen_m[2], 0.0);
  }
}

TEST(WindowPointCalibration, SpaceSkipsATargetAndEscCancels) {
  WindowRig rig;
  std::ostringstream log;
  press(*rig.screen, stimulus::Key::Space);
  PointCapture c = capture_points(*rig.pipeline, rig.clock, *rig.screen, {{0.1, 0.1}}, {}, log);
  EXPECT_EQ(c.skipped, std::vector<int>{0});
  EXPECT_FALSE(c.cancelled);
  EXPECT_NE(log.str().find("skipped: by the operator"), std::string::npos) << log.str();
  press(*rig.screen, stimulus::Key::Escape);
  c = capture_points(*rig.pipeline, rig.clock, *rig.screen, {{0.1, 0.1}, {0.3, 0.1}}, {}, log);
  EXPECT_TRUE(c.cancelled);
  EXPECT_TRUE(c.pairs.empty());
  EXPECT_TRUE(c.skipped.empty());
}

}  // namespace
}  // namespace chaserig::experiments
