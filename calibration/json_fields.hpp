// Reading JSON fields with errors that name the file and the field ("cam.json: K[1][2]: expected
// a number"), shared by the layout, camera and calibration file readers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace chaserig::calibration::json_fields {

// Parses a whole file; throws std::runtime_error "PATH: ..." when unreadable or not JSON.
nlohmann::json read_file(const std::string& path);
// Writes `value` pretty-printed; throws std::runtime_error naming the path when it cannot.
void write_file(const std::string& path, const nlohmann::json& value);

// `where` is the field's path for messages, e.g. "layout.json: tags[3].id".
const nlohmann::json& member(const nlohmann::json& object, const std::string& key,
                             const std::string& where);
double number(const nlohmann::json& value, const std::string& where);
int integer(const nlohmann::json& value, const std::string& where);
std::string string(const nlohmann::json& value, const std::string& where);
const nlohmann::json& array(const nlohmann::json& value, size_t size, const std::string& where);
const nlohmann::json& array(const nlohmann::json& value, const std::string& where);

}  // namespace chaserig::calibration::json_fields
