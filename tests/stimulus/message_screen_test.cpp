// What the subject sees between targets, as the X server shows it: a fullscreen window on the
// monitor, instructions and messages centred at their physical size in anti-aliased type, and
// the keys that end a message screen.
#include <gtest/gtest.h>

#include <set>

#include "stimulus/window_presenter.hpp"
#include "tests/stimulus/window_test_support.hpp"

namespace chaserig::stimulus {
namespace {

namespace acq = acquisition;
using testing::ink_box;
using testing::x_screenshot;

constexpr Rgb kBackground{0, 0, 64};

struct Fullscreen {
  acq::ManualClock clock;
  std::unique_ptr<WindowPresenter> presenter;
};

std::unique_ptr<Fullscreen> fullscreen_presenter(WindowPresenterOptions o = {}) {
  WindowOptions w;
  w.monitor = 0;
  w.vsync = false;
  auto window = std::make_unique<GlWindow>(w);
  const calibration::DisplayGeometry d = window_display(*window, std::nullopt, "");
  auto f = std::make_unique<Fullscreen>();
  o.background = kBackground;
  f->presenter = std::make_unique<WindowPresenter>(std::move(window), d,
                                                   std::vector<ScheduledTarget>{}, o, f->clock);
  f->presenter->capture_frames(true);
  return f;
}

TEST(MessageScreen, FillsTheMonitorWithTheTextCentredAtItsPhysicalSize) {
  WindowPresenterOptions o;
  o.text_mm = 12.0;
  auto f = fullscreen_presenter(o);
  WindowPresenter& p = *f->presenter;
  const calibration::DisplayGeometry& d = p.display();
  // Capitals without descenders or overshoot: the ink's height is the cap height.
  EXPECT_EQ(p.show_message("TAKE A BREAK"), MessageKey::none);
  const RgbImage screen = x_screenshot();
  ASSERT_EQ(screen.width, 1920);
  ASSERT_EQ(screen.height, 1080);
  // The window covers the whole screen: its corners are the message's background.
  for (const auto& [u, v] : {std::pair{0, 0}, {1919, 0}, {0, 1079}, {1919, 1079}}) {
    const std::uint8_t* px = screen.at(u, v);
    EXPECT_EQ((Rgb{px[0], px[1], px[2]}), kBackground) << u << "," << v;
  }
  const auto box = ink_box(screen, kBackground);
  ASSERT_TRUE(box);
  const auto [left, top, right, bottom] = *box;
  EXPECT_NEAR((left + right) / 2.0, 960.0, 1.5);
  EXPECT_NEAR((top + bottom) / 2.0, 540.0, 1.5);
  // The cap height on the glass, with a partly covered row above and below at most.
  const double mm_per_px = d.height_m / d.height_px * 1e3;
  EXPECT_GE((bottom - top) * mm_per_px, 12.0 - mm_per_px);
  EXPECT_LE((bottom - top) * mm_per_px, 12.0 + 2 * mm_per_px);
  // What the window drew is what the screen shows.
  const RgbImage& frame = p.last_frame();
  EXPECT_EQ(frame.pixels, screen.pixels);
}

TEST(MessageScreen, TextIsAntiAliased) {
  auto f = fullscreen_presenter();
  f->presenter->show_message("Take a break. Press Space when you are ready.");
  const RgbImage& frame = f->presenter->last_frame();
  std::size_t ink = 0, between = 0;
  std::set<int> levels;
  for (std::size_t i = 0; i < frame.pixels.size(); i += 3) {
    const Rgb c{frame.pixels[i], frame.pixels[i + 1], frame.pixels[i + 2]};
    if (c == kBackground) continue;
    ++ink;
    if (c.r < 200) ++between;  // the text is (200, 200, 200), blended toward the background
    levels.insert(c.r);
  }
  ASSERT_GT(ink, 1000u);
  EXPECT_GT(between, ink / 5);
  EXPECT_GT(levels.size(), 64u) << "a bitmap font has two colours";
}

TEST(MessageScreen, SpaceOrEnterAdvanceAndEscapeQuits) {
  auto f = fullscreen_presenter();
  WindowPresenter& p = *f->presenter;
  EXPECT_TRUE(p.has_screen());
  EXPECT_EQ(p.show_message("Break"), MessageKey::none);
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  EXPECT_EQ(p.show_message("Break"), MessageKey::advance);
  p.window().inject({InputEvent::Kind::Key, Key::Enter, true});
  EXPECT_EQ(p.show_message("Break"), MessageKey::advance);
  p.window().inject({InputEvent::Kind::Key, Key::Space, false});  // a release is not a press
  EXPECT_EQ(p.show_message("Break"), MessageKey::none);
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  p.window().inject({InputEvent::Kind::Key, Key::Escape, true});
  EXPECT_EQ(p.show_message("Break"), MessageKey::quit) << "Esc wins over a Space in one frame";
  EXPECT_TRUE(p.frame_log().flips().empty()) << "message frames are not the session's";
}

TEST(MessageScreen, IntroShowsTheBlocksInstructionsCentred) {
  WindowPresenterOptions o;
  o.countdown_s = 0.0;
  auto f = fullscreen_presenter(o);
  WindowPresenter& p = *f->presenter;
  p.set_instructions("Block 2 of 3: faster targets.");
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  ASSERT_TRUE(p.run_intro());
  const auto one = ink_box(p.last_frame(), kBackground);
  ASSERT_TRUE(one);
  EXPECT_NEAR(((*one)[0] + (*one)[2]) / 2.0, 960.0, 1.5);
  EXPECT_NEAR(((*one)[1] + (*one)[3]) / 2.0, 540.0, 1.5);
  // A longer text makes a taller block, still centred.
  p.set_instructions("Block 3 of 3.\nThe targets jump farther.\nKeep chasing their centres.");
  p.window().inject({InputEvent::Kind::Key, Key::Space, true});
  ASSERT_TRUE(p.run_intro());
  const auto three = ink_box(p.last_frame(), kBackground);
  ASSERT_TRUE(three);
  EXPECT_GT((*three)[3] - (*three)[1], (*one)[3] - (*one)[1] + 60);
  EXPECT_NEAR(((*three)[1] + (*three)[3]) / 2.0, 540.0, 1.5);
}

}  // namespace
}  // namespace chaserig::stimulus
