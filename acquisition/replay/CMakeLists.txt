# replay: a recorded session (motion.tsv) as a device.
add_library(chaserig_device_replay replay_source.cpp)
target_link_libraries(chaserig_device_replay PUBLIC chaserig_acquisition PRIVATE chaserig_warnings)
