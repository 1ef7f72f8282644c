chaserig_test(calibration
  SOURCES tag_detector_test.cpp pattern_layout_test.cpp screen_pose_test.cpp
          camera_intrinsics_test.cpp intrinsics_plausibility_test.cpp point_registration_test.cpp
          calibration_file_test.cpp
          display_geometry_test.cpp point_targets_test.cpp
          synthetic_camera.cpp
  LIBS chaserig_calibration)

find_package(PNG REQUIRED)  # the board test reads the PNG's pHYs back through libpng
chaserig_test(calibrate_command
  SOURCES calibrate_command_test.cpp synthetic_camera.cpp
  LIBS chaserig_experiments chaserig_calibration PNG::PNG)
