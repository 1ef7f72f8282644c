// Declared device options: parsing and checking a URI against them, and describing them.
#include "acquisition/device_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace chaserig::acquisition {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

template <typename T>
bool parse_number(const std::string& s, T& v) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  return ec == std::errc() && ptr == end && !s.empty() && std::isfinite(static_cast<double>(v));
}

}  // namespace

DeviceOption number_option(std::string name, double fallback, double min, double max,
                           std::string unit, std::string help) {
  DeviceOption o;
  o.name = std::move(name);
  o.type = OptionType::Number;
  o.fallback = number_text(fallback);
  o.min = min;
  o.max = max;
  o.unit = std::move(unit);
  o.help = std::move(help);
  return o;
}

DeviceOption integer_option(std::string name, std::optional<std::int64_t> fallback,
                            std::int64_t min, std::int64_t max, std::string help) {
  DeviceOption o;
  o.name = std::move(name);
  o.type = OptionType::Integer;
  if (fallback) o.fallback = std::to_string(*fallback);
  o.min = static_cast<double>(min);
  o.max = static_cast<double>(max);
  o.help = std::move(help);
  return o;
}

DeviceOption choice_option(std::string name, std::vector<std::string> choices, std::string help) {
  DeviceOption o;
  o.name = std::move(name);
  o.type = OptionType::Choice;
  o.fallback = choices.front();
  o.choices = std::move(choices);
  o.help = std::move(help);
  return o;
}

DeviceOption text_option(std::string name, std::optional<std::string> fallback, std::string help) {
  DeviceOption o;
  o.name = std::move(name);
  o.type = OptionType::Text;
  o.fallback = std::move(fallback);
  o.help = std::move(help);
  return o;
}

std::string describe(const DeviceOption& o) {
  std::string s = o.name + ": ";
  switch (o.type) {
    case OptionType::Number:
      s += "number";
      break;
    case OptionType::Integer:
      s += "integer";
      break;
    case OptionType::Choice:
      s += join(o.choices);
      break;
    case OptionType::Text:
      s += "text";
      break;
  }
  if (!o.unit.empty()) s += ", " + o.unit;
  if (o.type == OptionType::Number || o.type == OptionType::Integer) {
    const bool low = std::isfinite(o.min), high = std::isfinite(o.max) && o.max < 9e18;
    if (low && high) s += ", " + number_text(o.min) + " to " + number_text(o.max);
    if (low && !high) s += ", at least " + number_text(o.min);
  }
  if (!o.default_note.empty()) {
    s += ", default " + o.default_note;
  } else if (o.fallback && !o.fallback->empty()) {
    s += ", default " + *o.fallback;
  }
  return s + ". " + o.help;
}

DeviceOptions::DeviceOptions(const DeviceUri& uri, const std::vector<DeviceOption>& declared)
    : uri_(uri.text()), declared_(declared), given_(uri.options()) {
  std::vector<std::string> names;
  for (const auto& o : declared_) names.push_back(o.name);
  for (const auto& [key, value] : given_) {
    bool known = false;
    for (const auto& n : names) known = known || n == key;
    if (!known) {
      throw std::invalid_argument("device '" + uri_ + "': unknown option '" + key + "' for " +
                                  uri.scheme() + ": (known: " + join(names) + ")");
    }
    const DeviceOption& o = this->declared(key);
    const std::string where = "device '" + uri_ + "': option '" + key + "'";
    if (o.type == OptionType::Number || o.type == OptionType::Integer) {
      double v = 0.0;
      bool ok = false;
      if (o.type == OptionType::Number) {
        ok = parse_number(value, v);
      } else {
        std::int64_t i = 0;
        ok = parse_number(value, i);
        v = static_cast<double>(i);
      }
      if (!ok) {
        throw std::invalid_argument(where + " must be " +
                                    (o.type == OptionType::Number ? "a number" : "an integer") +
                                    ", got '" + value + "'");
      }
      if (v < o.min || v > o.max) {
        throw std::invalid_argument(where + " = " + value + " is outside [" + number_text(o.min) +
                                    ", " + number_text(o.max) + "]" +
                                    (o.unit.empty() ? "" : " " + o.unit));
      }
    } else if (o.type == OptionType::Choice) {
      bool ok = false;
      for (const auto& c : o.choices) ok = ok || c == value;
      if (!ok) {
        throw std::invalid_argument(where + " must be one of " + join(o.choices) + ", got '" +
                                    value + "'");
      }
    }
  }
}

DeviceOptions DeviceOptions::restricted_to(const std::vector<DeviceOption>& declared) const {
  DeviceOptions out = *this;
  out.declared_ = declared;
  std::erase_if(out.given_, [&](const auto& kv) {
    for (const auto& o : declared) {
      if (o.name == kv.first) return false;
    }
    return true;
  });
  return out;
}

const DeviceOption& DeviceOptions::declared(const std::string& name) const {
  for (const auto& o : declared_) {
    if (o.name == name) return o;
  }
  throw std::logic_error("device option '" + name + "' is not declared");
}

std::string DeviceOptions::value_or_default(const std::string& name) const {
  const DeviceOption& o = declared(name);
  const auto it = given_.find(name);
  if (it != given_.end()) return it->second;
  if (!o.fallback) throw std::logic_error("device option '" + name + "' has no default");
  return *o.fallback;
}

double DeviceOptions::number(const std::string& name) const {
  double v = 0.0;
  parse_number(value_or_default(name), v);
  return v;
}

std::int64_t DeviceOptions::integer(const std::string& name) const {
  std::int64_t v = 0;
  parse_number(value_or_default(name), v);
  return v;
}

std::string DeviceOptions::text(const std::string& name) const { return value_or_default(name); }

std::optional<std::int64_t> DeviceOptions::given_integer(const std::string& name) const {
  declared(name);
  if (!given(name)) return std::nullopt;
  return integer(name);
}

std::optional<std::string> DeviceOptions::given_text(const std::string& name) const {
  declared(name);
  const auto it = given_.find(name);
  if (it == given_.end()) return std::nullopt;
  return it->second;
}

}  // namespace chaserig::acquisition
