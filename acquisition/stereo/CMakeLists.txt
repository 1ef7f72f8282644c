# stereo: the fingertip seen by two calibrated cameras, frames paired by time and triangulated.
# Builds on the camera driver's frame transports, detectors, tracker and raw video.
add_library(chaserig_device_stereo
  stereo_rig.cpp
  stereo_source.cpp
)
target_link_libraries(chaserig_device_stereo PUBLIC chaserig_device_camera
  PRIVATE chaserig_warnings)
