// Generating a reproduced session: a subject model run as the `sim:` device under a recorded
// schedule or a new seeded one, written as a Motion-BIDS session like any recording.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "experiments/session_runner.hpp"

namespace chaserig::experiments {

struct GenerateRequest {
  std::filesystem::path model_json;
  // The schedule to reproduce (a recording's _events.tsv); none: one drawn from the seed.
  std::optional<std::filesystem::path> events_tsv;
  std::optional<std::uint64_t> seed;  // of the schedule and the subject; none: a fresh one
  std::optional<double> duration_s;   // a drawn schedule's length (required without events_tsv)
  std::filesystem::path dataset;
  std::string subject = "01";
  std::string session = "01";
  double rate_hz = 240.0;
  double noise_mm = 0.5;
};

struct GenerateResult {
  RunResult run;
  std::uint64_t seed = 0;  // the one used (drawn when the request had none)
};

// Checks everything before writing (InputError naming the file and field for an incomplete or
// out-of-range model, an unreadable or empty events file; std::invalid_argument for options),
// then records the session. _events.json's ChaseRig.Generated names the model file, the sources
// the model file names (its "sources", when it has them), its parameters and the schedule's
// origin.
GenerateResult generate_session(const GenerateRequest& request);

}  // namespace chaserig::experiments
