// Colour parsing: hex triplets and a short list of names, case-insensitive.
#include "stimulus/colour.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace chaserig::stimulus {

Rgb parse_colour(const std::string& text, const std::string& what) {
  std::string s = text;
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, Rgb> names = {
      {"black", {0, 0, 0}},      {"white", {255, 255, 255}}, {"grey", {128, 128, 128}},
      {"gray", {128, 128, 128}}, {"red", {255, 0, 0}},       {"green", {0, 255, 0}},
      {"blue", {0, 0, 255}},     {"yellow", {255, 255, 0}}};
  if (auto it = names.find(s); it != names.end()) return it->second;
  if (!s.empty() && s[0] == '#') s.erase(0, 1);
  if (s.size() == 6 &&
      std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isxdigit(c) != 0; })) {
    auto byte = [&](std::size_t k) {
      return static_cast<std::uint8_t>(std::stoi(s.substr(k, 2), nullptr, 16));
    };
    return {byte(0), byte(2), byte(4)};
  }
  throw std::invalid_argument(what + ": '" + text +
                              "' is not a colour (use #rrggbb or black, white, grey, red, green, "
                              "blue, yellow)");
}

}  // namespace chaserig::stimulus
