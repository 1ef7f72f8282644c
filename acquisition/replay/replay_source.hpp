// The `replay:` device: a recorded session's samples played back on the rig clock, as fast as
// possible (pace=asap) or in real time; the session's events drive the presenter.
#pragma once

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

// replay:PATH_TO_MOTION_TSV?pace=asap|realtime
DeviceScheme replay_scheme();

}  // namespace chaserig::acquisition
