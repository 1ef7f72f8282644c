// Atomic, durable replacement of a file written piece by piece.
#include "acquisition/dataset/file_io.hpp"

namespace chaserig::acquisition {

namespace fs = std::filesystem;

void write_stream_atomically(const fs::path& path, const std::function<void(AppendFile&)>& write) {
  const fs::path tmp = path.string() + ".tmp";
  fs::remove(tmp);
  {
    AppendFile out(tmp);
    write(out);
    out.close();  // fsyncs, so the rename never exposes a file whose bytes are not on disk
  }
  fs::rename(tmp, path);
}

}  // namespace chaserig::acquisition
