# camera: a fingertip marker tracked in the frames of a V4L2 camera or a video file (OpenCV
# VideoCapture), blob and AprilTag detectors, pixels onto a plane before the screen, and the raw
# video. Links chaserig_acquisition, chaserig_calibration for the tag detector and camera model,
# and chaserig_usb to wait for a camera that was unplugged.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio calib3d)
add_library(chaserig_device_camera
  marker_detector.cpp
  blob_detector.cpp
  tag_marker_detector.cpp
  marker_tracker.cpp
  plane_projector.cpp
  video_file_transport.cpp
  frame_stamper.cpp
  v4l2_transport.cpp
  camera_devices.cpp
  raw_video.cpp
  camera_options.cpp
  camera_source.cpp
)
target_link_libraries(chaserig_device_camera PUBLIC chaserig_acquisition chaserig_calibration
  ${OpenCV_LIBS} PRIVATE chaserig_usb chaserig_warnings)
