// Parsing and validating device URIs; every error names the URI and the option at fault.
#include "acquisition/device_uri.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace chaserig::acquisition {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

DeviceUri DeviceUri::parse(const std::string& text) {
  DeviceUri uri;
  uri.text_ = text;
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0) {
    throw std::invalid_argument("device '" + text + "': expected SCHEME:[PATH][?OPTIONS]");
  }
  uri.scheme_ = text.substr(0, colon);
  for (char c : uri.scheme_) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') {
      throw std::invalid_argument("device '" + text + "': bad scheme '" + uri.scheme_ + "'");
    }
  }
  const auto query = text.find('?', colon + 1);
  uri.path_ =
      text.substr(colon + 1, query == std::string::npos ? std::string::npos : query - colon - 1);
  if (query == std::string::npos) return uri;
  std::string rest = text.substr(query + 1);
  std::size_t pos = 0;
  while (pos <= rest.size()) {
    const auto amp = rest.find('&', pos);
    const std::string item =
        rest.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
    if (!item.empty()) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw std::invalid_argument("device '" + text + "': option '" + item +
                                    "' must be key=value");
      }
      const std::string key = item.substr(0, eq);
      if (uri.options_.count(key)) {
        throw std::invalid_argument("device '" + text + "': option '" + key + "' given twice");
      }
      uri.options_[key] = item.substr(eq + 1);
    }
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  return uri;
}

std::string DeviceUri::get_string(const std::string& key, const std::string& fallback) const {
  const auto it = options_.find(key);
  return it == options_.end() ? fallback : it->second;
}

// One numeric option: absent gives the fallback; unparsable, non-finite or out-of-range throws.
template <typename T>
T DeviceUri::get_number(const std::string& key, T fallback, T min, T max, const char* kind) const {
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  const std::string& s = it->second;
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(static_cast<double>(v))) {
    throw std::invalid_argument("device '" + text_ + "': option '" + key + "' must be " + kind +
                                ", got '" + s + "'");
  }
  if (v < min || v > max) {
    throw std::invalid_argument("device '" + text_ + "': option '" + key + "' = " + s +
                                " is outside [" + std::to_string(min) + ", " + std::to_string(max) +
                                "]");
  }
  return v;
}

double DeviceUri::get_double(const std::string& key, double fallback, double min,
                             double max) const {
  return get_number(key, fallback, min, max, "a number");
}

std::int64_t DeviceUri::get_int(const std::string& key, std::int64_t fallback, std::int64_t min,
                                std::int64_t max) const {
  return get_number(key, fallback, min, max, "an integer");
}

std::string DeviceUri::get_choice(const std::string& key,
                                  const std::vector<std::string>& choices) const {
  const std::string v = get_string(key, choices.front());
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  throw std::invalid_argument("device '" + text_ + "': option '" + key + "' must be one of " +
                              join(choices) + ", got '" + v + "'");
}

void DeviceUri::check_known(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : options_) {
    bool ok = false;
    for (const auto& k : known) ok = ok || k == key;
    if (!ok) {
      throw std::invalid_argument("device '" + text_ + "': unknown option '" + key + "' for " +
                                  scheme_ + ": (known: " + join(known) + ")");
    }
  }
}

}  // namespace chaserig::acquisition
