// Which font file the subject's screens are set in: fontconfig's match for DejaVu Sans, else
// Debian's fonts-dejavu-core path.
#pragma once

#include <string>

namespace chaserig::stimulus {

inline constexpr const char* kDejaVuSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Throws std::runtime_error saying which package to install when neither exists.
std::string find_font_file();

}  // namespace chaserig::stimulus
