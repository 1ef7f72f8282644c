// Device URIs: `scheme:path?key=value&key=value` (e.g. `sim:?rate=240&seed=7`,
// `replay:/data/x_motion.tsv?pace=realtime`), percent-encoded as RFC 3986 allows.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace chaserig::acquisition {

class DeviceUri {
 public:
  // Throws std::invalid_argument naming the URI when it has no scheme, a malformed option or a
  // bad percent escape. The path and option values are percent-decoded (%20 a space, %3F a `?`,
  // %26 an `&`), so any file name can be given.
  static DeviceUri parse(const std::string& text);

  const std::string& text() const { return text_; }
  const std::string& scheme() const { return scheme_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return options_.count(key) != 0; }
  // The decoded value as given, or nullopt; typed access goes through DeviceOptions.
  std::optional<std::string> value(const std::string& key) const;
  const std::map<std::string, std::string>& options() const { return options_; }

 private:
  std::string text_, scheme_, path_;
  std::map<std::string, std::string> options_;
};

}  // namespace chaserig::acquisition
