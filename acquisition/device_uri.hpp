// Device URIs: `scheme:path?key=value&key=value` (e.g. `sim:?rate=240&seed=7`,
// `replay:/data/x_motion.tsv?pace=realtime`), with typed, validated access to the options.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace chaserig::acquisition {

class DeviceUri {
 public:
  // Throws std::invalid_argument naming the URI when it has no scheme or a malformed option.
  static DeviceUri parse(const std::string& text);

  const std::string& text() const { return text_; }
  const std::string& scheme() const { return scheme_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return options_.count(key) != 0; }

  // Each getter throws std::invalid_argument "URI: option 'key' ..." on a bad value.
  std::string get_string(const std::string& key, const std::string& fallback) const;
  double get_double(const std::string& key, double fallback, double min, double max) const;
  std::int64_t get_int(const std::string& key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max) const;
  std::string get_choice(const std::string& key, const std::vector<std::string>& choices) const;

  // Rejects options not in `known`, so a typo is an error rather than a silent default.
  void check_known(const std::vector<std::string>& known) const;

 private:
  template <typename T>
  T get_number(const std::string& key, T fallback, T min, T max, const char* kind) const;

  std::string text_, scheme_, path_;
  std::map<std::string, std::string> options_;
};

}  // namespace chaserig::acquisition
