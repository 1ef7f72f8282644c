// Small file helpers shared by the dataset writer and readers: whole-file reads and atomic
// replacement (write a temporary, fsync, rename), so a crash never leaves half a JSON file.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "acquisition/dataset/append_file.hpp"

namespace chaserig::acquisition {

std::string read_text_file(const std::filesystem::path& path);  // throws naming the path
// Throws naming the path when the file is not valid JSON or not a JSON object.
nlohmann::json read_json_file(const std::filesystem::path& path);
void write_file_atomically(const std::filesystem::path& path, const std::string& content);
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j);
// The same for a file too large to hold in memory: `write` appends its text piece by piece.
void write_stream_atomically(const std::filesystem::path& path,
                             const std::function<void(AppendFile&)>& write);

}  // namespace chaserig::acquisition
