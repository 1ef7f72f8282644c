// JSON files read with named errors, typed field getters, and atomic durable writes.
#include "fitting/core/json_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace chaserig {

namespace fs = std::filesystem;

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json_file(const fs::path& path) {
  const std::string text = read_text_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(path.string() + ": expected a JSON object");
  return j;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  // The process's own temporary, so processes writing the same file at once (shards of one
  // fit) never write into each other's: whichever renames last wins, each a whole file.
  std::string tmp_name = path.string();
  tmp_name += '.';
  tmp_name += std::to_string(::getpid());
  tmp_name += ".tmp";
  const fs::path tmp = tmp_name;
  const auto fail = [&](const std::string& what) {
    throw OutputError(path.string() + ": " + what + " (" + std::strerror(errno) + ")");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      errno = saved;
      fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    fail("fsync failed");
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw OutputError(path.string() + ": cannot replace (" + ec.message() + ")");
}

void write_json_atomically(const fs::path& path, const nlohmann::json& value) {
  write_file_atomically(path, value.dump(2) + "\n");
}

namespace json {
namespace {
[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}
}  // namespace

std::string member_name(const std::string& where, const std::string& key) {
  // Inside a file ("f.json: display") fields join with '.', at its top with ': '.
  return where + (where.find(": ") != std::string::npos ? "." : ": ") + key;
}

const nlohmann::json& member(const nlohmann::json& object, const std::string& key,
                             const std::string& where) {
  if (!object.is_object()) fail(where, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) fail(member_name(where, key), "missing");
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
  try {
    return value.get<int>();
  } catch (const nlohmann::json::exception&) {
    fail(where, "integer out of range");
  }
}

std::string string(const nlohmann::json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "expected a string");
  return value.get<std::string>();
}

const nlohmann::json& object(const nlohmann::json& value, const std::string& where) {
  if (!value.is_object()) fail(where, "expected an object");
  return value;
}

const nlohmann::json& array(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array()) fail(where, "expected an array");
  return value;
}

const nlohmann::json& array(const nlohmann::json& value, std::size_t size,
                            const std::string& where) {
  if (!value.is_array() || value.size() != size) {
    fail(where, "expected an array of " + std::to_string(size));
  }
  return value;
}

double required_number(const nlohmann::json& object, const std::string& key,
                       const std::string& where) {
  return number(member(object, key, where), member_name(where, key));
}

std::optional<double> optional_number(const nlohmann::json& object, const std::string& key,
                                      const std::string& where) {
  if (!object.is_object()) fail(where, "expected an object");
  if (!object.contains(key)) return std::nullopt;
  return number(object.at(key), member_name(where, key));
}

double in_range(double x, double lo, double hi, const std::string& where) {
  if (!(x >= lo && x <= hi)) {
    std::ostringstream m;
    m << "must be in [" << lo << ", " << hi << "], got " << x;
    fail(where, m.str());
  }
  return x;
}

}  // namespace json
}  // namespace chaserig
