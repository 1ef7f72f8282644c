// A private X server for window tests: starts Xvfb on a display number it picks itself
// (-displayfd), points DISPLAY at it, and kills it on teardown or if the test process dies.
#pragma once

#include <gtest/gtest.h>
#include <sys/types.h>

namespace chaserig::testing {

class XvfbDisplay : public ::testing::Environment {
 public:
  void SetUp() override;
  void TearDown() override;

 private:
  pid_t pid_ = -1;
};

}  // namespace chaserig::testing
