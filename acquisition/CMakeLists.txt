# acquisition: the rig clock, the device interface and registry, the built-in drivers (one
# folder each), and the Motion-BIDS session files they record into.
add_library(chaserig_acquisition
  clock.cpp
  sample.cpp
  device_uri.cpp
  registry.cpp
  sample_guard.cpp
  dataset/append_file.cpp
  dataset/bids_paths.cpp
  dataset/csv_import.cpp
  dataset/file_io.cpp
  dataset/position_frame.cpp
  dataset/session_format.cpp
  dataset/session_reader.cpp
  dataset/session_recovery.cpp
  dataset/session_writer.cpp
  sim/capture_frame.cpp
  sim/sim_source.cpp
  sim/sim_truth.cpp
  replay/replay_source.cpp
  fault/fault_source.cpp
)
target_include_directories(chaserig_acquisition PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_acquisition PUBLIC chaserig_fitting nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE chaserig_warnings)
