// An append-only text file for incremental recording: buffered writes, a flush that hands the
// bytes to the kernel, and fsync for durability. Write errors (disk full) surface as exceptions.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace chaserig::acquisition {

class AppendFile {
 public:
  // Creates the file; refuses one that exists, so a recorded session is never overwritten.
  explicit AppendFile(const std::filesystem::path& path);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void append(std::string_view text);  // buffered; flushes by itself past 64 KiB
  void flush();                        // to the kernel: survives a killed process
  void sync();                         // flush + fsync: survives a power cut
  void close();
  const std::filesystem::path& path() const { return path_; }
  int descriptor() const { return fd_; }  // for a BackgroundSync; -1 once closed
  std::size_t bytes_written() const { return bytes_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t bytes_ = 0;
};

}  // namespace chaserig::acquisition
