// fsync of recording files on a thread of their own, every interval, so a slow disk never
// stalls the recording loop (or a window's frames); its first failure is kept for the writer.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace chaserig::acquisition {

class BackgroundSync {
 public:
  // `files`: (descriptor, path for messages), open until stop() returns.
  BackgroundSync(std::vector<std::pair<int, std::string>> files, std::chrono::milliseconds every);
  ~BackgroundSync();
  BackgroundSync(const BackgroundSync&) = delete;
  BackgroundSync& operator=(const BackgroundSync&) = delete;

  void stop();  // idempotent; after it the descriptors may be closed
  // The first fsync that failed ("PATH: fsync failed (why)"), if any.
  std::optional<std::string> error() const;

 private:
  void run();

  std::vector<std::pair<int, std::string>> files_;
  std::chrono::milliseconds every_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::optional<std::string> error_;
  std::thread thread_;
};

}  // namespace chaserig::acquisition
