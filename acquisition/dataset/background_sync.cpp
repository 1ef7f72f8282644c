// The syncing thread: fsync each file, then wait out the interval (or a stop).
#include "acquisition/dataset/background_sync.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace chaserig::acquisition {

BackgroundSync::BackgroundSync(std::vector<std::pair<int, std::string>> files,
                               std::chrono::milliseconds every)
    : files_(std::move(files)), every_(every), thread_([this] { run(); }) {}

BackgroundSync::~BackgroundSync() { stop(); }

void BackgroundSync::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

std::optional<std::string> BackgroundSync::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void BackgroundSync::run() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, every_, [&] { return stop_; })) {
    lock.unlock();
    for (const auto& [fd, path] : files_) {
      if (::fsync(fd) != 0) {
        const std::string why = path + ": fsync failed (" + std::strerror(errno) + ")";
        std::lock_guard failed(mutex_);
        if (!error_) error_ = why;
      }
    }
    lock.lock();
  }
}

}  // namespace chaserig::acquisition
