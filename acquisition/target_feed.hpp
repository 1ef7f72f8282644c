// What a source may know of the stimulus: the targets the presenter has shown, with the rig time
// of the frame that showed them. The simulated subject watches this as a person watches a screen.
#pragma once

#include <array>
#include <mutex>
#include <vector>

#include "acquisition/clock.hpp"

namespace chaserig::acquisition {

struct ShownTarget {
  int index = 0;
  TimeNs onset_ns = 0;
  std::array<double, 2> position_m{};  // screen frame, on the screen plane
};

class TargetFeed {
 public:
  virtual ~TargetFeed() = default;
  // Appends the targets shown at or before `t` that this feed has not yet reported, in order.
  virtual void targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) = 0;
};

// The targets a recording loop has shown, handed to a source reading on its own thread: the loop
// publishes each onset as it logs it, the source reads them under the same lock.
class PublishedTargets final : public TargetFeed {
 public:
  void publish(const ShownTarget& t);
  void targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) override;

 private:
  std::mutex mutex_;
  std::vector<ShownTarget> shown_;  // published, not yet read
};

// A feed whose target is set after the source that reads it was opened (the presenter needs the
// source's recorded schedule first).
class TargetFeedRelay final : public TargetFeed {
 public:
  void attach(TargetFeed* feed) { feed_ = feed; }
  void targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) override {
    if (feed_) feed_->targets_shown_until(t, out);
  }

 private:
  TargetFeed* feed_ = nullptr;
};

}  // namespace chaserig::acquisition
