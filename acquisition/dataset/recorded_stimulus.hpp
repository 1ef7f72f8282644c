// A recorded session's own stimulus (its events and display), which a replay shows again; shared
// by every driver that replays a recording (motion.tsv, or a raw capture under sourcedata/).
#pragma once

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/source.hpp"

namespace chaserig::acquisition {

// The events (empty when the session has none) and ChaseRig.Display (null when absent).
RecordedStimulus recorded_stimulus_of(const SessionPaths& session);

}  // namespace chaserig::acquisition
