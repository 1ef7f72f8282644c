// A one-page PDF holding one 8-bit grey image that fills a page of a given physical size, so that
// printing it at 100 % reproduces the image's true size (a PNG's DPI is often ignored by printers).
#pragma once

#include <filesystem>

#include "stimulus/image.hpp"

namespace chaserig::stimulus {

// The page (MediaBox) is width_pt x height_pt PostScript points (1/72 inch). Throws
// std::runtime_error naming the file when it cannot be written.
void write_grey_pdf(const std::filesystem::path& path, const GreyImage& image, double width_pt,
                    double height_pt);

}  // namespace chaserig::stimulus
