// An 8-bit RGB colour and its command-line spelling ("#rrggbb" or a few names), for the target,
// the background and the overlays the presenter draws.
#pragma once

#include <cstdint>
#include <string>

namespace chaserig::stimulus {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// "#rrggbb", "rrggbb" or one of black, white, grey, red, green, blue, yellow; throws
// std::invalid_argument naming `what` (the option) otherwise.
Rgb parse_colour(const std::string& text, const std::string& what);

}  // namespace chaserig::stimulus
