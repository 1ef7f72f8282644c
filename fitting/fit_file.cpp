// FIT_JSON submovements and stimuli to and from JSON, every field checked on read with an error
// naming the file and the field's path (e.g. "submovements[3].start").
#include "fitting/fit_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace chaserig::fitting {
namespace {

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

const nlohmann::json& field(const nlohmann::json& obj, const char* key, const std::string& where,
                            const std::string& path) {
  if (!obj.is_object() || !obj.contains(key)) {
    throw std::runtime_error(where + ": missing field '" + path + "." + key + "'");
  }
  return obj.at(key);
}

double number(const nlohmann::json& obj, const char* key, const std::string& where,
              const std::string& path) {
  const auto& v = field(obj, key, where, path);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw std::runtime_error(where + ": field '" + path + "." + key + "' must be a finite number");
  }
  return v.get<double>();
}

Vec3 vec(const nlohmann::json& obj, const char* key, const std::string& where,
         const std::string& path) {
  const auto& v = field(obj, key, where, path);
  const std::string name = path + "." + key;
  if (!v.is_array() || v.size() != 3) {
    throw std::runtime_error(where + ": field '" + name + "' must be an array [x, y, z]");
  }
  Vec3 out;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
      throw std::runtime_error(where + ": field '" + name + "' must hold finite numbers");
    }
    out[k] = v[k].get<double>();
  }
  return out;
}

const nlohmann::json& array(const nlohmann::json& fit, const char* key, const std::string& where) {
  if (!fit.is_object() || !fit.contains(key) || !fit.at(key).is_array()) {
    throw std::runtime_error(where + ": field '" + key + "' must be an array");
  }
  return fit.at(key);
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
  }
  return out;
}

SessionInput session_from_fit_json(const nlohmann::json& fit, const std::string& where) {
  SessionInput session;
  const auto& subs = array(fit, "submovements", where);
  for (std::size_t i = 0; i < subs.size(); ++i) {
    const std::string path = "submovements[" + std::to_string(i) + "]";
    Submovement s;
    s.onset_s = number(subs[i], "onset", where, path);
    s.duration_s = number(subs[i], "end", where, path) - s.onset_s;
    if (s.duration_s <= 0.0) {
      throw std::runtime_error(where + ": field '" + path + ".end' must be after its onset");
    }
    s.start_m = vec(subs[i], "start", where, path);
    s.displacement_m = vec(subs[i], "displacement", where, path);
    s.amplitude_m = norm(s.displacement_m);
    s.peak_speed_mps = 1.875 * s.amplitude_m / s.duration_s;
    session.submovements.push_back(s);
  }
  const auto& stimuli = array(fit, "stimuli", where);
  for (std::size_t i = 0; i < stimuli.size(); ++i) {
    const std::string path = "stimuli[" + std::to_string(i) + "]";
    const auto& index = field(stimuli[i], "index", where, path);
    if (!index.is_number_integer()) {
      throw std::runtime_error(where + ": field '" + path + ".index' must be an integer");
    }
    session.stimuli.push_back({index.get<int>(), number(stimuli[i], "onset", where, path),
                               vec(stimuli[i], "position", where, path)});
  }
  return session;
}

}  // namespace chaserig::fitting
