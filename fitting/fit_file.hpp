// The parts of a FIT_JSON file (issue 3: `chaserig fit --out`) the model fit reads and the
// stimulus matching writes: "submovements" and "stimuli", in seconds and metres, screen frame.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fitting/model_fit.hpp"

namespace chaserig::fitting {

// "stimuli": [{"index", "onset", "position": [x, y, z], "reaction_time": s or null, "reached"}],
// one per stimulus in `stimuli` (which match_stimuli produced `matching` from).
nlohmann::json stimuli_to_json(const std::vector<Stimulus>& stimuli,
                               const StimulusMatching& matching);

// "submovements": [{"onset", "end", "amplitude", "peak_speed", "start", "displacement",
// "stimulus"}] in order.
nlohmann::json submovements_to_json(const std::vector<Submovement>& submovements);

// Reads "submovements" and "stimuli" of a FIT_JSON object back into a session to fit; the
// matching fields (stimulus, reaction_time, reached) are ignored, as fit_model matches again.
// A missing or malformed field throws std::runtime_error naming `where` and the field.
SessionInput session_from_fit_json(const nlohmann::json& fit, const std::string& where);

}  // namespace chaserig::fitting
