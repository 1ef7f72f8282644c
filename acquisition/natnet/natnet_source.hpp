// The `natnet:` device: an OptiTrack Motive server streaming NatNet (3.0 to 4.1), one rigid body
// or labelled marker as the fingertip, its frames timed by the server's clock mapped to the rig's.
#pragma once

#include "acquisition/device_scheme.hpp"

namespace chaserig::acquisition {

// natnet:?server=IP&local=IP&mode=unicast|multicast&command_port=1510&data_port=1511
//        &group=239.255.42.99&body=NAME|ID (or marker=ID)&timeout=2
DeviceScheme natnet_scheme();

}  // namespace chaserig::acquisition
