# stimulus: display geometry, the jump schedule, and the presenters that show it on the rig clock
# (headless, and a GLFW/OpenGL window with FreeType text), plus the AprilTag calibration pattern
# and its PNG.
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)

add_library(chaserig_stimulus
  schedule.cpp
  headless_presenter.cpp
  colour.cpp
  png_file.cpp
  pdf_file.cpp
  tag_pattern.cpp
  gl_window.cpp
  gl_draw.cpp
  frame_log.cpp
  window_display.cpp
  display_size.cpp
  window_presenter.cpp
  font_file.cpp
  text_raster.cpp
  screen_text.cpp
  calibration_screen.cpp
  character_scene.cpp
)
target_include_directories(chaserig_stimulus PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_stimulus PUBLIC chaserig_calibration chaserig_acquisition chaserig_model
  nlohmann_json::nlohmann_json
  PRIVATE glfw OpenGL::GL OpenGL::GLX PNG::PNG ZLIB::ZLIB Freetype::Freetype Fontconfig::Fontconfig apriltag::apriltag apriltag::apriltag-utils
  chaserig_warnings)
