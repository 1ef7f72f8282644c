// Reading and writing the model JSON file, with every field checked and errors naming the field.
// Keys follow the interface exactly; extra keys (r2, n_submovements) are ignored on read.
#include "fitting/model_params.hpp"

#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "fitting/core/json_file.hpp"

namespace chaserig::fitting {
namespace {

// A parameter is optional (the paper's value stays) but, when given, a finite number >= 0.
void read_field(const nlohmann::json& obj, const char* key, const std::string& where, double& out) {
  const auto x = json::optional_number(obj, key, where);
  if (!x) return;
  if (*x < 0.0) {
    throw InputError(json::member_name(where, key) + ": must be >= 0, got " + obj.at(key).dump());
  }
  out = *x;
}

}  // namespace

ModelParams model_from_json(const nlohmann::json& j, const std::string& where) {
  json::object(j, where);
  ModelParams m;
  read_field(j, "t_reaction", where, m.t_reaction_s);
  if (j.contains("reach")) {
    const std::string reach = json::member_name(where, "reach");
    json::object(j.at("reach"), reach);
    read_field(j.at("reach"), "a", reach, m.reach_a_s_per_m);
    read_field(j.at("reach"), "b", reach, m.reach_b_s);
  }
  read_field(j, "eps_reach", where, m.eps_reach_s);
  if (j.contains("eps_target")) {
    const std::string eps = json::member_name(where, "eps_target");
    json::object(j.at("eps_target"), eps);
    read_field(j.at("eps_target"), "h", eps, m.eps_target_h);
    read_field(j.at("eps_target"), "c", eps, m.eps_target_c_m);
    read_field(j.at("eps_target"), "d", eps, m.eps_target_d_m);
  }
  read_field(j, "correction_threshold", where, m.correction_threshold_m);
  if (m.reach_b_s <= 0.0 && m.reach_a_s_per_m <= 0.0) {
    throw InputError(where + ": 'reach' gives zero duration for every distance");
  }
  return m;
}

nlohmann::json model_to_json(const ModelParams& m) {
  return {{"t_reaction", m.t_reaction_s},
          {"reach", {{"a", m.reach_a_s_per_m}, {"b", m.reach_b_s}}},
          {"eps_reach", m.eps_reach_s},
          {"eps_target", {{"h", m.eps_target_h}, {"c", m.eps_target_c_m}, {"d", m.eps_target_d_m}}},
          {"correction_threshold", m.correction_threshold_m}};
}

ModelParams load_model(const std::filesystem::path& path) {
  return model_from_json(read_json_file(path), path.string());
}

ModelParams complete_model_from_json(const nlohmann::json& j, const std::string& where) {
  json::object(j, where);
  json::required_number(j, "t_reaction", where);
  json::required_number(j, "eps_reach", where);
  for (const auto& [group, keys] :
       {std::pair<const char*, std::vector<const char*>>{"reach", {"a", "b"}},
        {"eps_target", {"h", "c", "d"}}}) {
    const std::string name = json::member_name(where, group);
    const auto& g = json::object(json::member(j, group, where), name);
    for (const char* key : keys) json::required_number(g, key, name);
  }
  const ModelParams m = model_from_json(j, where);
  json::in_range(m.t_reaction_s, 0.0, 2.0, json::member_name(where, "t_reaction"));
  return m;
}

ModelParams load_complete_model(const std::filesystem::path& path) {
  return complete_model_from_json(read_json_file(path), path.string());
}

}  // namespace chaserig::fitting
