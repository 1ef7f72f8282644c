# natnet: the OptiTrack NatNet client (parser, clock mapping, UDP transport, pcap raw capture).
# Links chaserig_acquisition only; libpcap writes and reads the raw capture.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
add_library(chaserig_device_natnet
  natnet_packet.cpp
  natnet_clock.cpp
  natnet_transport.cpp
  natnet_source.cpp
)
target_link_libraries(chaserig_device_natnet PUBLIC chaserig_acquisition
  PRIVATE PkgConfig::PCAP chaserig_warnings)
