chaserig_test(acquisition
  SOURCES clock_test.cpp device_uri_test.cpp session_files_test.cpp sim_source_test.cpp
          capture_frame_test.cpp sim_truth_test.cpp pipeline_test.cpp frame_mapping_test.cpp
          background_sync_test.cpp
  LIBS chaserig_devices chaserig_sim chaserig_acquisition)
# hid: the descriptor and report parsers on real devices' descriptors, the source over scripted
# transports, and a run recorded then replayed through the whole program (hence experiments).
chaserig_test(hid
  SOURCES hid_parser_test.cpp hid_source_test.cpp
  LIBS chaserig_experiments chaserig_device_hid chaserig_devices chaserig_usb)
# natnet: the parser, the clock mapping and the client against a loopback server emulator (also
# under TSan: the transport has a thread of its own; alone, since the clock mapping is checked
# against the wall clock); then whole sessions through the program.
add_library(chaserig_natnet_emulator STATIC natnet_emulator.cpp)
target_link_libraries(chaserig_natnet_emulator PUBLIC chaserig_device_natnet
  PRIVATE chaserig_warnings)
chaserig_test(acquisition_natnet SERIAL
  SOURCES natnet_test.cpp
  LIBS chaserig_natnet_emulator chaserig_devices chaserig_device_natnet chaserig_acquisition)
chaserig_test(acquisition_natnet_session
  SOURCES natnet_session_test.cpp
  LIBS chaserig_natnet_emulator chaserig_experiments)
# usb: when a device that left counts as back, and the udev rule printed for one we cannot open.
chaserig_test(acquisition_usb
  SOURCES usb_presence_test.cpp
  LIBS chaserig_usb)
