# The rendered camera views of a calibration pattern, for these tests, the camera scenes and the
# calibration benchmark.
add_library(chaserig_synthetic_camera STATIC synthetic_camera.cpp)
target_include_directories(chaserig_synthetic_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chaserig_synthetic_camera PUBLIC chaserig_calibration Eigen3::Eigen
  PRIVATE chaserig_warnings)

chaserig_test(calibration
  SOURCES tag_detector_test.cpp pattern_layout_test.cpp screen_pose_test.cpp
          camera_intrinsics_test.cpp intrinsics_plausibility_test.cpp point_registration_test.cpp
          calibration_file_test.cpp
          display_geometry_test.cpp point_targets_test.cpp
  LIBS chaserig_synthetic_camera)

find_package(PNG REQUIRED)  # the board test reads the PNG's pHYs back through libpng
chaserig_test(calibrate_command
  SOURCES calibrate_command_test.cpp
  LIBS chaserig_experiments chaserig_synthetic_camera PNG::PNG)
