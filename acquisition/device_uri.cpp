// Parsing device URIs; every error names the URI and the part at fault.
#include "acquisition/device_uri.hpp"

#include <cctype>
#include <stdexcept>

namespace chaserig::acquisition {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// %XX escapes decoded; `+` stays a plus (URIs, unlike HTML forms, do not mean a space by it).
std::string percent_decoded(const std::string& s, const std::string& uri) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    const int hi = i + 1 < s.size() ? hex_digit(s[i + 1]) : -1;
    const int lo = i + 2 < s.size() ? hex_digit(s[i + 2]) : -1;
    if (hi < 0 || lo < 0) {
      throw std::invalid_argument("device '" + uri + "': bad percent escape '" + s.substr(i, 3) +
                                  "' (write %25 for a literal %)");
    }
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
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
  uri.path_ = percent_decoded(
      text.substr(colon + 1, query == std::string::npos ? std::string::npos : query - colon - 1),
      text);
  if (query == std::string::npos) return uri;
  const std::string rest = text.substr(query + 1);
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
      const std::string key = percent_decoded(item.substr(0, eq), text);
      if (uri.options_.count(key)) {
        throw std::invalid_argument("device '" + text + "': option '" + key + "' given twice");
      }
      uri.options_[key] = percent_decoded(item.substr(eq + 1), text);
    }
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  return uri;
}

std::optional<std::string> DeviceUri::value(const std::string& key) const {
  const auto it = options_.find(key);
  if (it == options_.end()) return std::nullopt;
  return it->second;
}

}  // namespace chaserig::acquisition
