// Buffered append-only file over POSIX write/fsync, with errors that name the file.
#include "acquisition/dataset/append_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace chaserig::acquisition {

namespace {
constexpr std::size_t kBufferLimit = 64 * 1024;
}

AppendFile::AppendFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error(path.string() + ": cannot create (" + std::strerror(errno) + ")");
  }
  buffer_.reserve(kBufferLimit);
}

AppendFile::~AppendFile() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; an explicit close() reports the error.
  }
}

void AppendFile::append(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kBufferLimit) flush();
}

void AppendFile::flush() {
  if (fd_ < 0) return;
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "no progress";
      buffer_.erase(0, done);  // keep what was not written, so nothing is silently lost
      throw std::runtime_error(path_.string() + ": write failed (" + why + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += done;
  buffer_.clear();
}

void AppendFile::sync() {
  flush();
  if (fd_ >= 0 && ::fsync(fd_) != 0) {
    throw std::runtime_error(path_.string() + ": fsync failed (" + std::strerror(errno) + ")");
  }
}

void AppendFile::close() {
  if (fd_ < 0) return;
  sync();
  ::close(fd_);
  fd_ = -1;
}

}  // namespace chaserig::acquisition
