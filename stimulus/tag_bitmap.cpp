// The family is created once per call and destroyed with its own destroy function; bitmaps are
// small (10x10), so there is no cache to invalidate.
#include "stimulus/tag_bitmap.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace chaserig::stimulus {

namespace {
using FamilyPtr = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;
FamilyPtr family() { return FamilyPtr(tag36h11_create(), tag36h11_destroy); }
}  // namespace

int tag36h11_code_count() { return static_cast<int>(family()->ncodes); }

GreyImage tag36h11_bitmap(int id) {
  FamilyPtr fam = family();
  if (id < 0 || id >= static_cast<int>(fam->ncodes)) {
    throw std::out_of_range("tag36h11 has ids 0.." + std::to_string(fam->ncodes - 1) + ", not " +
                            std::to_string(id));
  }
  image_u8_t* im = apriltag_to_image(fam.get(), id);
  GreyImage out(im->width, im->height, 255);
  for (int v = 0; v < im->height; ++v) {
    for (int u = 0; u < im->width; ++u) out.at(u, v) = im->buf[v * im->stride + u];
  }
  image_u8_destroy(im);
  return out;
}

}  // namespace chaserig::stimulus
