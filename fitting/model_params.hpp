// The paper's generative chasing model parameters (section 4.1) and their JSON file, which both
// `sim:` reads and `chaserig model fit` writes. Units: seconds and metres.
#pragma once

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace chaserig::fitting {

struct ModelParams {
  double t_reaction_s = 0.155;      // a target enters the reach list this long after it appears
  double reach_a_s_per_m = 0.4008;  // T_reach(l) = a l + b
  double reach_b_s = 0.3637;
  double eps_reach_s = 0.13;  // duration jitter: + eps_reach * U(-1, 1)
  double eps_target_h = 0.5;  // goal jitter per axis: h l for l <= d, c beyond
  double eps_target_c_m = 0.05;
  double eps_target_d_m = 0.05;
  double correction_threshold_m = 0.01;  // a reach ending farther than this gets a correction

  double reach_duration_s(double distance_m) const {
    return reach_a_s_per_m * distance_m + reach_b_s;
  }
  double eps_target_m(double distance_m) const {
    return distance_m <= eps_target_d_m ? eps_target_h * distance_m : eps_target_c_m;
  }
};

// JSON: {"t_reaction", "reach": {"a", "b"}, "eps_reach", "eps_target": {"h", "c", "d"}} plus the
// optional "correction_threshold". Missing keys keep the paper's defaults; a wrong type, a
// non-finite or a negative value throws std::runtime_error naming `where` and the field.
ModelParams model_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json model_to_json(const ModelParams& m);
ModelParams load_model(const std::filesystem::path& path);
// As above, but every parameter of the model must be given (correction_threshold alone may be
// left to its default) and t_reaction must not exceed 2 s (the fit's own bound): a file that is
// to reproduce a subject must describe one, not fall back on the paper's subject unnoticed.
ModelParams complete_model_from_json(const nlohmann::json& j, const std::string& where);
ModelParams load_complete_model(const std::filesystem::path& path);

}  // namespace chaserig::fitting
