// The one Xvfb of the window test binary, registered once for all its test files.
#include "tests/stimulus/xvfb_display.hpp"

[[maybe_unused]] static ::testing::Environment* const kXvfb =
    ::testing::AddGlobalTestEnvironment(new chaserig::testing::XvfbDisplay);
