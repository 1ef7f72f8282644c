// The `fault:` device: a simulated subject whose device misbehaves on schedule (stalls,
// disconnects, time going backwards, NaN, infinite and out-of-range values), for testing the rig.
#pragma once

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

// fault:?stall_at=S&stall_s=S&disconnect_at=S&reconnect=0|1&backwards_at=S&nan_at=S&inf_at=S
//        &range_at=S&end_at=S plus the sim: options (rate, noise_mm, seed, model, hover_mm).
DeviceScheme fault_scheme();

}  // namespace chaserig::acquisition
