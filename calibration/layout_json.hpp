// The pattern layout file (issue 4 item 4): {"display": {"width_px", "height_px", "width_m",
// "height_m"}, "family", "tags": [{"id", "corners_px": [[u,v] x4], "corners_m": [[x,y] x4]}]}.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "calibration/pattern_layout.hpp"

namespace chaserig::calibration {

nlohmann::json layout_to_json(const PatternLayout& layout);
// `where` names the source in error messages (a path). Throws std::runtime_error naming the field
// for a missing or malformed field, an unknown family or a repeated tag id.
PatternLayout layout_from_json(const nlohmann::json& json, const std::string& where);

PatternLayout read_layout(const std::string& path);
void write_layout(const std::string& path, const PatternLayout& layout);

}  // namespace chaserig::calibration
