// The recording files' fsync thread: it runs without the recording loop, and a failed fsync is
// kept for the writer to report (here a descriptor that is not open, as a vanished disk gives).
#include "acquisition/dataset/background_sync.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace chaserig::acquisition {
namespace {

TEST(BackgroundSync, AFailedFsyncIsKeptWithTheFileName) {
  BackgroundSync sync({{-1, "sub-1_motion.tsv"}}, std::chrono::milliseconds(1));
  // Bounded wait for the thread's first round; nothing is asserted about time.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!sync.error() && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
  ASSERT_TRUE(sync.error().has_value());
  EXPECT_EQ(*sync.error(), "sub-1_motion.tsv: fsync failed (Bad file descriptor)");
  sync.stop();
  sync.stop();  // idempotent
}

TEST(BackgroundSync, StopsPromptlyWithALongInterval) {
  BackgroundSync sync({}, std::chrono::hours(1));
  sync.stop();  // returns at once: the wait ends on the stop, not on the hour
  EXPECT_FALSE(sync.error().has_value());
}

}  // namespace
}  // namespace chaserig::acquisition
