// The published-targets feed: a locked hand-over from the recording loop to a source's thread.
#include "acquisition/target_feed.hpp"

#include <algorithm>

namespace chaserig::acquisition {

void PublishedTargets::publish(const ShownTarget& t) {
  std::lock_guard lock(mutex_);
  shown_.push_back(t);
}

void PublishedTargets::targets_shown_until(TimeNs t, std::vector<ShownTarget>& out) {
  std::lock_guard lock(mutex_);
  const auto due = std::find_if(shown_.begin(), shown_.end(),
                                [&](const ShownTarget& s) { return s.onset_ns > t; });
  out.insert(out.end(), shown_.begin(), due);
  shown_.erase(shown_.begin(), due);
}

}  // namespace chaserig::acquisition
