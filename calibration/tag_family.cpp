// Maps family names to libapriltag's create/destroy pairs; one explicit table, no lookup magic.
#include "calibration/tag_family.hpp"

#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h10.h>
#include <tag36h11.h>
#include <tagCircle21h7.h>
#include <tagCircle49h12.h>
#include <tagCustom48h12.h>
#include <tagStandard41h12.h>
#include <tagStandard52h13.h>

#include <stdexcept>

namespace chaserig::calibration {
namespace {

struct FamilyEntry {
  const char* name;
  apriltag_family* (*create)();
  void (*destroy)(apriltag_family*);
};

constexpr FamilyEntry kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag36h10", tag36h10_create, tag36h10_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
};

const FamilyEntry& find_family(const std::string& name) {
  for (const auto& entry : kFamilies) {
    if (name == entry.name) return entry;
  }
  std::string known;
  for (const auto& entry : kFamilies) known += std::string(known.empty() ? "" : ", ") + entry.name;
  throw std::runtime_error("unknown AprilTag family '" + name + "' (known: " + known + ")");
}

}  // namespace

TagFamily::TagFamily(const std::string& name)
    : name_(name), family_(find_family(name).create(), find_family(name).destroy) {}

int TagFamily::code_count() const { return static_cast<int>(family_->ncodes); }
int TagFamily::border_modules() const { return family_->width_at_border; }
int TagFamily::total_modules() const { return family_->total_width; }

std::vector<std::string> TagFamily::known_names() {
  std::vector<std::string> names;
  for (const auto& entry : kFamilies) names.emplace_back(entry.name);
  return names;
}

}  // namespace chaserig::calibration
