// PNG through libpng's simplified API (png_image), which handles every colour type on read. The
// simplified writer has no pHYs, so the chunk is spliced in after IHDR (where the PNG spec allows
// it) with zlib's CRC: simpler and safer than libpng's setjmp-based full API.
#include <png.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "stimulus/image.hpp"

namespace chaserig::stimulus {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A pHYs chunk: the same pixels per metre along x and y, unit metre.
std::vector<std::uint8_t> phys_chunk(double pixels_per_metre) {
  const auto ppm = static_cast<std::uint32_t>(std::lround(pixels_per_metre));
  std::vector<std::uint8_t> chunk;
  put_u32(chunk, 9);
  for (const char c : {'p', 'H', 'Y', 's'}) chunk.push_back(static_cast<std::uint8_t>(c));
  put_u32(chunk, ppm);
  put_u32(chunk, ppm);
  chunk.push_back(1);
  // The CRC covers the type and the data, not the length.
  put_u32(chunk, static_cast<std::uint32_t>(crc32(0L, chunk.data() + 4, 13)));
  return chunk;
}

}  // namespace

void write_grey_png(const std::filesystem::path& path, const GreyImage& image,
                    double pixels_per_metre) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_GRAY;
  png_alloc_size_t size = 0;
  std::vector<std::uint8_t> bytes;
  bool encoded = png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(),
                                           image.width, nullptr) != 0;
  if (encoded) {
    bytes.resize(size);
    encoded = png_image_write_to_memory(&png, bytes.data(), &size, 0, image.pixels.data(),
                                        image.width, nullptr) != 0;
    bytes.resize(size);
  }
  if (!encoded) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path.string() + ": cannot encode PNG (" + why + ")");
  }
  if (pixels_per_metre > 0) {
    constexpr std::size_t kAfterIhdr = 8 + 4 + 4 + 13 + 4;  // signature, IHDR length/type/data/CRC
    const auto chunk = phys_chunk(pixels_per_metre);
    bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(kAfterIhdr), chunk.begin(),
                 chunk.end());
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write PNG");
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
