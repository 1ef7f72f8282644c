// Images in memory, row-major from the top-left pixel: 8-bit grey (patterns) and 8-bit RGB
// (window read-back), with PNG files written and read through libpng.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace chaserig::stimulus {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height
  GreyImage() = default;
  GreyImage(int w, int h, std::uint8_t fill)
      : width(w),
        height(h),
        pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}
  std::uint8_t& at(int u, int v) { return pixels[static_cast<std::size_t>(v) * width + u]; }
  std::uint8_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3, r g b
  const std::uint8_t* at(int u, int v) const {
    return &pixels[(static_cast<std::size_t>(v) * width + u) * 3];
  }
};

// Throws std::runtime_error naming the file when it cannot be written or read; read_grey_png
// accepts any PNG and converts it to 8-bit grey. A positive pixels_per_metre is recorded in the
// file (pHYs), so a viewer or printer knows the image's physical size.
void write_grey_png(const std::filesystem::path& path, const GreyImage& image,
                    double pixels_per_metre = 0.0);
GreyImage read_grey_png(const std::filesystem::path& path);

}  // namespace chaserig::stimulus
