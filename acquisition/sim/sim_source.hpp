// The `sim:` device: a simulated subject who watches the presenter's targets and moves the
// fingertip by the generative chasing model, with sensor noise and dropouts. Deterministic by seed.
#pragma once

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

// sim:?rate=240&noise_mm=0.5&seed=7&model=FILE&hover_mm=20&dropout=0&dropout_ms=20&drop=0
DeviceScheme sim_scheme();
// Its declared options, which fault: shares.
std::vector<DeviceOption> sim_options();

}  // namespace chaserig::acquisition
