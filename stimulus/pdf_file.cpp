// Written by hand (five objects and an xref table) rather than through cairo: the image goes in
// losslessly as one Flate (zlib) stream at its own resolution, with no resampling to worry about.
#include "stimulus/pdf_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace chaserig::stimulus {
namespace {

std::string deflate(const std::vector<std::uint8_t>& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, data.data(),
                static_cast<uLong>(data.size()), Z_BEST_COMPRESSION) != Z_OK) {
    throw std::runtime_error("cannot compress the image");
  }
  out.resize(size);
  return out;
}

std::string points(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(4) << v;
  return s.str();
}

}  // namespace

void write_grey_pdf(const std::filesystem::path& path, const GreyImage& image, double width_pt,
                    double height_pt) {
  const std::string w = points(width_pt), h = points(height_pt);
  const std::string pixels = deflate(image.pixels);
  std::ostringstream content, page, xobject, contents;
  content << "q " << w << " 0 0 " << h << " 0 0 cm /Im0 Do Q\n";
  page << "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " << w << " " << h
       << "] /Resources << /XObject << /Im0 4 0 R >> >> /Contents 5 0 R >>";
  xobject << "<< /Type /XObject /Subtype /Image /Width " << image.width << " /Height "
          << image.height
          << " /ColorSpace /DeviceGray /BitsPerComponent 8 /Filter /FlateDecode /Length "
          << pixels.size() << " >>\nstream\n"
          << pixels << "\nendstream";
  contents << "<< /Length " << content.str().size() << " >>\nstream\n"
           << content.str() << "endstream";
  const std::vector<std::string> objects = {"<< /Type /Catalog /Pages 2 0 R >>",
                                            "<< /Type /Pages /Kids [3 0 R] /Count 1 >>", page.str(),
                                            xobject.str(), contents.str()};

  std::string pdf = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";  // the binary comment marks a binary file
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1);
    pdf += " 0 obj\n";
    pdf += objects[i];
    pdf += "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 ";
  pdf += std::to_string(objects.size() + 1);
  pdf += "\n0000000000 65535 f \n";
  for (const std::size_t at : offsets) {
    char entry[21];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", at);
    pdf += entry;
  }
  pdf += "trailer\n<< /Size ";
  pdf += std::to_string(objects.size() + 1);
  pdf += " /Root 1 0 R >>\nstartxref\n";
  pdf += std::to_string(xref);
  pdf += "\n%%EOF\n";

  std::ofstream out(path, std::ios::binary);
  out.write(pdf.data(), static_cast<std::streamsize>(pdf.size()));
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write PDF");
}

}  // namespace chaserig::stimulus
