// Generating a reproduced session through the experiment loop with the simulated subject, so a
// reproduction is written by the same code, in the same layout, as any recording.
#include "experiments/session_generate.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/run_seed.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"
#include "fitting/model_params.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

// RFC 3986 percent-encoding of everything but unreserved characters and '/', so any file name
// survives as a device URI option value.
std::string uri_encoded(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      char esc[4];
      std::snprintf(esc, sizeof esc, "%%%02X", c);
      out += esc;
    }
  }
  return out;
}

// The schedule of an events file, with the display its sidecar (_events.json) records, if any.
acquisition::RecordedStimulus schedule_of(const fs::path& events_tsv) {
  acquisition::RecordedStimulus r;
  r.events = acquisition::read_events(events_tsv);
  if (r.events.empty()) {
    throw InputError(events_tsv.string() + ": no targets (rows of onset, duration, x, y)");
  }
  fs::path sidecar = events_tsv;
  sidecar.replace_extension(".json");
  if (fs::exists(sidecar)) {
    const auto j = read_json_file(sidecar);
    if (j.contains("ChaseRig") && j["ChaseRig"].is_object() && j["ChaseRig"].contains("Display")) {
      r.display = j["ChaseRig"]["Display"];
    }
  }
  return r;
}

}  // namespace

GenerateResult generate_session(const GenerateRequest& req) {
  if (!req.events_tsv && !req.duration_s) {
    throw std::invalid_argument("generate: give --events EVENTS_TSV, or --seed N --duration S");
  }
  if (req.events_tsv && req.duration_s) {
    throw std::invalid_argument("generate: --duration is the events file's own with --events");
  }
  const fitting::ModelParams params = fitting::load_complete_model(req.model_json);
  const nlohmann::json model_file = read_json_file(req.model_json);

  GenerateResult result;
  result.seed = seed_or_fresh(req.seed);
  RunRequest r;
  const std::string model = fs::absolute(req.model_json).lexically_normal().string();
  char options[96];
  std::snprintf(options, sizeof options, "sim:?rate=%.17g&noise_mm=%.17g&model=", req.rate_hz,
                req.noise_mm);
  r.device_uri = options;
  r.device_uri += uri_encoded(model);
  r.dataset = req.dataset;
  r.subject = req.subject;
  r.session = req.session;
  r.seed = result.seed;
  r.duration_s = req.duration_s;
  nlohmann::json generated = {{"Model", model},
                              {"ModelSources", model_file.value("sources", nlohmann::json())},
                              {"Parameters", fitting::model_to_json(params)},
                              {"RateHz", req.rate_hz},
                              {"NoiseMm", req.noise_mm}};
  if (req.events_tsv) {
    r.recorded_schedule = schedule_of(*req.events_tsv);
    r.recorded_schedule_origin = fs::absolute(*req.events_tsv).lexically_normal().string();
    generated["Schedule"] = r.recorded_schedule_origin;
  } else {
    generated["Schedule"] = "generated from the seed";
  }
  r.extra_facts = {{"Generated", generated}};
  result.run = run_session(r);
  return result;
}

}  // namespace chaserig::experiments
