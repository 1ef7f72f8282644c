// Reading and writing the model JSON file, with every field checked and errors naming the field.
// Keys follow the interface exactly; extra keys (r2, n_submovements) are ignored on read.
#include "fitting/model_params.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace chaserig::fitting {
namespace {

void read_field(const nlohmann::json& obj, const char* key, const std::string& where,
                const std::string& path, double& out, bool may_be_zero = true) {
  if (!obj.contains(key)) return;
  const auto& v = obj.at(key);
  const std::string name = path.empty() ? key : path + "." + key;
  if (!v.is_number()) throw std::runtime_error(where + ": field '" + name + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < 0.0 || (!may_be_zero && x == 0.0)) {
    throw std::runtime_error(where + ": field '" + name + "' must be a finite number " +
                             (may_be_zero ? ">= 0" : "> 0") + ", got " + v.dump());
  }
  out = x;
}

const nlohmann::json& object_field(const nlohmann::json& j, const char* key,
                                   const std::string& where) {
  const auto& v = j.at(key);
  if (!v.is_object()) throw std::runtime_error(where + ": field '" + key + "' must be an object");
  return v;
}

}  // namespace

ModelParams model_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": a model must be a JSON object");
  ModelParams m;
  read_field(j, "t_reaction", where, "", m.t_reaction_s);
  if (j.contains("reach")) {
    const auto& r = object_field(j, "reach", where);
    read_field(r, "a", where, "reach", m.reach_a_s_per_m);
    read_field(r, "b", where, "reach", m.reach_b_s);
  }
  read_field(j, "eps_reach", where, "", m.eps_reach_s);
  if (j.contains("eps_target")) {
    const auto& e = object_field(j, "eps_target", where);
    read_field(e, "h", where, "eps_target", m.eps_target_h);
    read_field(e, "c", where, "eps_target", m.eps_target_c_m);
    read_field(e, "d", where, "eps_target", m.eps_target_d_m);
  }
  read_field(j, "correction_threshold", where, "", m.correction_threshold_m);
  if (m.reach_b_s <= 0.0 && m.reach_a_s_per_m <= 0.0) {
    throw std::runtime_error(where + ": 'reach' gives zero duration for every distance");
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
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open model file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  return model_from_json(j, path.string());
}

}  // namespace chaserig::fitting
