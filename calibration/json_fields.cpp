// Field readers that turn nlohmann's type errors into one message naming the file and field.
#include "calibration/json_fields.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace chaserig::calibration::json_fields {
namespace {
[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}
}  // namespace

nlohmann::json read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("not valid JSON (") + e.what() + ")");
  }
}

void write_file(const std::string& path, const nlohmann::json& value) {
  std::ofstream out(path);
  if (!out) fail(path, "cannot write file");
  out << value.dump(2) << "\n";
  if (!out) fail(path, "cannot write file");
}

const nlohmann::json& member(const nlohmann::json& object, const std::string& key,
                             const std::string& where) {
  if (!object.is_object()) fail(where, "expected an object");
  const auto it = object.find(key);
  // Inside a file ("f.json: display") fields join with '.', at its top with ': '.
  const bool nested = where.find(": ") != std::string::npos;
  if (it == object.end()) fail(where + (nested ? "." : ": ") + key, "missing");
  return *it;
}

double number(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number()) fail(where, "expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(where, "expected a finite number");
  return x;
}

int integer(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number_integer()) fail(where, "expected an integer");
  return value.get<int>();
}

std::string string(const nlohmann::json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "expected a string");
  return value.get<std::string>();
}

const nlohmann::json& array(const nlohmann::json& value, size_t size, const std::string& where) {
  if (!value.is_array() || value.size() != size) {
    fail(where, "expected an array of " + std::to_string(size));
  }
  return value;
}

const nlohmann::json& array(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array()) fail(where, "expected an array");
  return value;
}

}  // namespace chaserig::calibration::json_fields
