# camera: the detectors, tracker, plane and raw video on rendered frames, then whole sessions from
# rendered videos through the program (accuracy against the simulated fingertip, occlusions, a
# distractor, the raw capture and its replay, bad input).
add_library(chaserig_camera_scene STATIC camera_scene.cpp)
target_include_directories(chaserig_camera_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chaserig_camera_scene PUBLIC chaserig_synthetic_camera Eigen3::Eigen
  PRIVATE chaserig_warnings)
chaserig_test(camera
  SOURCES camera_parts_test.cpp
  LIBS chaserig_camera_scene chaserig_device_camera)
add_library(chaserig_rendered_session STATIC rendered_session.cpp user_calibration.cpp)
target_link_libraries(chaserig_rendered_session PUBLIC chaserig_camera_scene chaserig_experiments
  PRIVATE chaserig_warnings)
chaserig_test(camera_session
  SOURCES camera_session_test.cpp
  LIBS chaserig_rendered_session chaserig_device_camera)
add_dependencies(test_camera_session chaserig)
target_compile_definitions(test_camera_session PRIVATE CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
chaserig_test(stereo
  SOURCES stereo_test.cpp
  LIBS chaserig_rendered_session chaserig_device_stereo)
