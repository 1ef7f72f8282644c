// Streamed atomic replacement of a file (write a temporary, fsync, rename) for the dataset writer,
// so a crash never leaves half a file; the whole-file helpers come with it from chaserig_core.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "acquisition/dataset/append_file.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::acquisition {

// write_file_atomically for a file too large to hold in memory: `write` appends its text piece
// by piece. Whole-file reads and writes are chaserig_core's (fitting/core/json_file.hpp).
void write_stream_atomically(const std::filesystem::path& path,
                             const std::function<void(AppendFile&)>& write);

}  // namespace chaserig::acquisition
