# acquisition: the rig clock, the device interface, declared options, the pipeline and the
# Motion-BIDS session files (chaserig_acquisition, which links nothing of ours but core); one
# folder and target per driver; the registry of drivers (chaserig_devices). A real driver links
# chaserig_acquisition only, never the decomposition or the model fit.
add_library(chaserig_acquisition
  clock.cpp
  sample.cpp
  device_uri.cpp
  device_options.cpp
  frame_mapping.cpp
  interrupt.cpp
  target_feed.cpp
  sample_guard.cpp
  pipeline/pipeline.cpp
  dataset/append_file.cpp
  dataset/background_sync.cpp
  dataset/bids_paths.cpp
  dataset/csv_import.cpp
  dataset/file_io.cpp
  dataset/position_frame.cpp
  dataset/recorded_stimulus.cpp
  dataset/session_format.cpp
  dataset/session_reader.cpp
  dataset/session_recovery.cpp
  dataset/session_writer.cpp
)
target_include_directories(chaserig_acquisition PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_acquisition PUBLIC chaserig_core nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE chaserig_warnings)

add_subdirectory(camera)
add_subdirectory(hid)
add_subdirectory(natnet)
add_subdirectory(replay)
add_subdirectory(sim)
add_subdirectory(stereo)
add_subdirectory(usb)

add_library(chaserig_devices registry.cpp)
target_link_libraries(chaserig_devices PUBLIC chaserig_acquisition
  PRIVATE chaserig_device_camera chaserig_device_stereo chaserig_device_hid chaserig_device_natnet chaserig_device_replay chaserig_sim
  chaserig_warnings)
