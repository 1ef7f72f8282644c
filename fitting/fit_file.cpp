// FIT_JSON submovements and stimuli to and from JSON, every field checked on read with an error
// naming the file and the field's path (e.g. "submovements[3].start").
#include "fitting/fit_file.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fitting/core/json_file.hpp"

namespace chaserig::fitting {
namespace {

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

// A Vec3 member: an array of 3 finite numbers.
Vec3 vec(const nlohmann::json& obj, const char* key, const std::string& where) {
  const std::string name = json::member_name(where, key);
  const auto& v = json::array(json::member(obj, key, where), 3, name);
  Vec3 out;
  for (std::size_t k = 0; k < 3; ++k) {
    out[k] = json::number(v[k], name + "[" + std::to_string(k) + "]");
  }
  return out;
}

}  // namespace

nlohmann::json stimuli_to_json(const std::vector<Stimulus>& stimuli,
                               const StimulusMatching& matching) {
  if (stimuli.size() != matching.stimuli.size()) {
    throw std::invalid_argument("stimuli_to_json: the matching is of another stimulus list");
  }
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < stimuli.size(); ++k) {
    const auto rt = matching.stimuli[k].reaction_time_s();
    out.push_back({{"index", stimuli[k].index},
                   {"onset", stimuli[k].onset_s},
                   {"position", vec_json(stimuli[k].position_m)},
                   {"reaction_time", rt ? nlohmann::json(*rt) : nlohmann::json(nullptr)},
                   {"reached", matching.stimuli[k].reached()}});
  }
  return out;
}

nlohmann::json submovements_to_json(const std::vector<Submovement>& submovements) {
  nlohmann::json out = nlohmann::json::array();
  for (const Submovement& s : submovements) {
    out.push_back(
        {{"onset", s.onset_s},
         {"end", s.end_s()},
         {"amplitude", s.amplitude_m},
         {"peak_speed", s.peak_speed_mps},
         {"start", vec_json(s.start_m)},
         {"displacement", vec_json(s.displacement_m)},
         {"stimulus", s.stimulus ? nlohmann::json(*s.stimulus) : nlohmann::json(nullptr)}});
    if (s.se) {  // an infinite error (no information) is written as null
      const auto finite = [](double v) {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
      };
      out.back()["se"] = {{"onset", finite(s.se->onset_s)},
                          {"duration", finite(s.se->duration_s)},
                          {"amplitude", finite(s.se->amplitude_m)}};
    }
  }
  return out;
}

SessionInput session_from_fit_json(const nlohmann::json& fit, const std::string& where) {
  SessionInput session;
  const auto& subs = json::array(json::member(fit, "submovements", where),
                                 json::member_name(where, "submovements"));
  for (std::size_t i = 0; i < subs.size(); ++i) {
    const std::string path = where + ": submovements[" + std::to_string(i) + "]";
    Submovement s;
    s.onset_s = json::required_number(subs[i], "onset", path);
    s.duration_s = json::required_number(subs[i], "end", path) - s.onset_s;
    if (s.duration_s <= 0.0) throw InputError(path + ".end: must be after its onset");
    s.start_m = vec(subs[i], "start", path);
    s.displacement_m = vec(subs[i], "displacement", path);
    s.amplitude_m = norm(s.displacement_m);
    s.peak_speed_mps = 1.875 * s.amplitude_m / s.duration_s;
    if (const auto se = subs[i].find("se"); se != subs[i].end()) {  // optional; null = unknown
      const std::string se_path = path + ".se";
      const auto error = [&](const char* key) {
        const auto& v = json::member(*se, key, se_path);
        if (v.is_null()) return std::numeric_limits<double>::infinity();
        const double x = json::number(v, json::member_name(se_path, key));
        if (!(x >= 0.0)) throw InputError(json::member_name(se_path, key) + ": must be >= 0");
        return x;
      };
      s.se = StandardErrors{error("onset"), error("duration"), error("amplitude")};
    }
    session.submovements.push_back(s);
  }
  const auto& stimuli =
      json::array(json::member(fit, "stimuli", where), json::member_name(where, "stimuli"));
  for (std::size_t i = 0; i < stimuli.size(); ++i) {
    const std::string path = where + ": stimuli[" + std::to_string(i) + "]";
    const int index = json::integer(json::member(stimuli[i], "index", path), path + ".index");
    const double onset_s = json::required_number(stimuli[i], "onset", path);
    session.stimuli.push_back({index, onset_s, vec(stimuli[i], "position", path)});
  }
  return session;
}

}  // namespace chaserig::fitting
