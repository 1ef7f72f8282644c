// The one JSON layer: reading a file (every nlohmann error becomes an InputError naming the file),
// typed field getters whose errors name the file and field, and atomic writes (OutputError).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fitting/core/errors.hpp"

namespace chaserig {

// The whole file as text; throws InputError "PATH: cannot open for reading".
std::string read_text_file(const std::filesystem::path& path);
// Parses a whole file whose top level is an object (every file format of ours is one); throws
// InputError "PATH: ..." when it is unreadable, not JSON, or not an object.
nlohmann::json read_json_file(const std::filesystem::path& path);

// Replaces `path` so that a crash leaves either the old file or the new one, never half of one:
// writes PATH.PID.tmp in the same folder (a rename is atomic only within one file system), fsyncs
// it, then renames it over `path`. Throws OutputError naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);
// The JSON pretty-printed (2 spaces) with a final newline, written as above.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value);

// Field getters. `where` names what is read for messages: "layout.json" for a file's top level,
// "layout.json: tags[3]" inside it. A member of `where` is named "where: key" at the top level and
// "where.key" inside, so a message reads "cam.json: K[1][2]: expected a number". All throw
// InputError.
namespace json {

std::string member_name(const std::string& where, const std::string& key);
const nlohmann::json& member(const nlohmann::json& object, const std::string& key,
                             const std::string& where);
double number(const nlohmann::json& value, const std::string& where);  // finite
int integer(const nlohmann::json& value, const std::string& where);
std::string string(const nlohmann::json& value, const std::string& where);
const nlohmann::json& object(const nlohmann::json& value, const std::string& where);
const nlohmann::json& array(const nlohmann::json& value, const std::string& where);
const nlohmann::json& array(const nlohmann::json& value, std::size_t size,
                            const std::string& where);

// A finite number member that must be present.
double required_number(const nlohmann::json& object, const std::string& key,
                       const std::string& where);
// A finite number member, or nullopt when the key is absent (null counts as present: an error).
std::optional<double> optional_number(const nlohmann::json& object, const std::string& key,
                                      const std::string& where);
// `x` itself, or InputError "where: must be in [lo, hi], got x" (either bound inclusive).
double in_range(double x, double lo, double hi, const std::string& where);

}  // namespace json
}  // namespace chaserig
