// Layout file reading (validated field by field) and writing.
#include "calibration/layout_json.hpp"

#include <set>

#include "fitting/core/json_file.hpp"

namespace chaserig::calibration {
namespace jf = chaserig::json;

namespace {

nlohmann::json corners_to_json(const std::array<Point2, 4>& corners) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : corners) out.push_back({p[0], p[1]});
  return out;
}

std::array<Point2, 4> corners_from_json(const nlohmann::json& value, const std::string& where) {
  jf::array(value, 4, where);
  std::array<Point2, 4> corners;
  for (size_t k = 0; k < 4; ++k) {
    const std::string at = where + "[" + std::to_string(k) + "]";
    jf::array(value[k], 2, at);
    corners[k] = {jf::number(value[k][0], at + "[0]"), jf::number(value[k][1], at + "[1]")};
  }
  return corners;
}

}  // namespace

nlohmann::json layout_to_json(const PatternLayout& layout) {
  nlohmann::json tags = nlohmann::json::array();
  for (const auto& tag : layout.tags) {
    tags.push_back({{"id", tag.id},
                    {"corners_px", corners_to_json(tag.corners_px)},
                    {"corners_m", corners_to_json(tag.corners_m)}});
  }
  return {{"display", display_to_json(layout.display)}, {"family", layout.family}, {"tags", tags}};
}

PatternLayout layout_from_json(const nlohmann::json& json, const std::string& where) {
  PatternLayout layout;
  const auto& display = jf::member(json, "display", where);
  const std::string dw = where + ": display";
  layout.display = display_from_json(display, dw);
  // A layout states its display in full: a missing field is an error, not the default panel.
  for (const char* key : {"width_px", "height_px", "width_m", "height_m"})
    jf::member(display, key, dw);
  layout.family = jf::string(jf::member(json, "family", where), where + ": family");
  const TagFamily family(layout.family);  // rejects unknown families with the known list
  const auto& tags = jf::array(jf::member(json, "tags", where), where + ": tags");
  std::set<int> ids;
  for (size_t i = 0; i < tags.size(); ++i) {
    const std::string at = where + ": tags[" + std::to_string(i) + "]";
    TagPlacement tag;
    tag.id = jf::integer(jf::member(tags[i], "id", at), at + ".id");
    if (tag.id < 0 || tag.id >= family.code_count()) {
      throw InputError(at + ".id: " + std::to_string(tag.id) + " is not in " + layout.family);
    }
    if (!ids.insert(tag.id).second) {
      throw InputError(at + ".id: " + std::to_string(tag.id) + " appears twice");
    }
    tag.corners_px = corners_from_json(jf::member(tags[i], "corners_px", at), at + ".corners_px");
    tag.corners_m = corners_from_json(jf::member(tags[i], "corners_m", at), at + ".corners_m");
    layout.tags.push_back(tag);
  }
  if (layout.tags.empty()) throw InputError(where + ": tags: the layout has no tags");
  return layout;
}

PatternLayout read_layout(const std::string& path) {
  return layout_from_json(read_json_file(path), path);
}

void write_layout(const std::string& path, const PatternLayout& layout) {
  write_json_atomically(path, layout_to_json(layout));
}

}  // namespace chaserig::calibration
