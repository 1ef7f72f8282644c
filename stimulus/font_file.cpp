// fontconfig knows where a system keeps its fonts (and substitutes a sans face when DejaVu is
// not there); the fixed path covers a fontconfig whose configuration cannot be read.
#include "stimulus/font_file.hpp"

#include <fontconfig/fontconfig.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

namespace chaserig::stimulus {

namespace {

std::string fontconfig_match(const char* family) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) return {};
  std::unique_ptr<FcConfig, decltype(&FcConfigDestroy)> config_owner(config, FcConfigDestroy);
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> pattern(
      FcNameParse(reinterpret_cast<const FcChar8*>(family)), FcPatternDestroy);
  if (!pattern) return {};
  FcConfigSubstitute(config, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> match(
      FcFontMatch(config, pattern.get(), &result), FcPatternDestroy);
  FcChar8* file = nullptr;
  if (!match || FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch || !file) {
    return {};
  }
  return reinterpret_cast<const char*>(file);
}

}  // namespace

std::string find_font_file() {
  const std::string matched = fontconfig_match("DejaVu Sans:style=Book");
  std::error_code ec;
  if (!matched.empty() && std::filesystem::is_regular_file(matched, ec)) return matched;
  if (std::filesystem::is_regular_file(kDejaVuSansPath, ec)) return kDejaVuSansPath;
  std::string message = "no font for the window's text: fontconfig found none and ";
  message += kDejaVuSansPath;
  message += " is missing; install fonts-dejavu-core (scripts/setup does)";
  throw std::runtime_error(message);
}

}  // namespace chaserig::stimulus
