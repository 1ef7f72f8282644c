chaserig_test(calibration
  SOURCES tag_detector_test.cpp screen_pose_test.cpp synthetic_camera.cpp
  LIBS chaserig_calibration)
