chaserig_test(stimulus
  SOURCES schedule_test.cpp headless_presenter_test.cpp
    frame_log_test.cpp tag_pattern_test.cpp text_raster_test.cpp
    display_size_test.cpp
  LIBS chaserig_stimulus apriltag::apriltag apriltag::apriltag-utils)

# Window tests: the test process starts its own Xvfb (xvfb_display.cpp) and stops it, so they
# run as one process and pay for one server.
find_package(X11 REQUIRED)
add_library(chaserig_window_test_support STATIC xvfb_display.cpp window_test_support.cpp)
target_link_libraries(chaserig_window_test_support PUBLIC chaserig_stimulus GTest::gtest
  PRIVATE X11::X11 chaserig_warnings)
chaserig_test(stimulus_window WINDOW
  SOURCES window_presenter_test.cpp window_errors_test.cpp calibration_screen_test.cpp
    message_screen_test.cpp
    character_scene_test.cpp xvfb_environment.cpp
  LIBS chaserig_window_test_support)
