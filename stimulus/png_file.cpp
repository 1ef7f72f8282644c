// PNG through libpng's simplified API (png_image), which handles every colour type on read.
#include <png.h>

#include <cstring>
#include <stdexcept>

#include "stimulus/image.hpp"

namespace chaserig::stimulus {

void write_grey_png(const std::filesystem::path& path, const GreyImage& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_GRAY;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), image.width, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path.string() + ": cannot write PNG (" + why + ")");
  }
}

GreyImage read_grey_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error(path.string() + ": cannot read PNG (" + png.message + ")");
  }
  png.format = PNG_FORMAT_GRAY;
  GreyImage out(static_cast<int>(png.width), static_cast<int>(png.height), 0);
  if (!png_image_finish_read(&png, nullptr, out.pixels.data(), out.width, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path.string() + ": cannot decode PNG (" + why + ")");
  }
  return out;
}

}  // namespace chaserig::stimulus
