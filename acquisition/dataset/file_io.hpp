// Small file helpers shared by the dataset writer and readers: whole-file reads and atomic
// replacement (write a temporary, fsync, rename), so a crash never leaves half a JSON file.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace chaserig::acquisition {

std::string read_text_file(const std::filesystem::path& path);  // throws naming the path
// Throws naming the path when the file is not valid JSON or not a JSON object.
nlohmann::json read_json_file(const std::filesystem::path& path);
void write_file_atomically(const std::filesystem::path& path, const std::string& content);
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j);

}  // namespace chaserig::acquisition
