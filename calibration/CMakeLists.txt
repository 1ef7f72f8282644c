# calibration: AprilTag detection and rendering, pattern layouts, camera intrinsics, screen pose,
# capture-to-screen point registration and the calibration file. Depends on fitting (Vec3).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

add_library(chaserig_calibration
  tag_family.cpp
  tag_id_ranges.cpp
  tag_detector.cpp
  display_geometry.cpp
  tag_render.cpp
  pattern_layout.cpp
  layout_json.cpp
  camera_model.cpp
  camera_intrinsics.cpp
  intrinsics_plausibility.cpp
  view_coverage.cpp
  stereo_extrinsics.cpp
  screen_pose.cpp
  point_registration.cpp
  point_table.cpp
  point_targets.cpp
  still_window.cpp
  calibration_file.cpp
)
target_include_directories(chaserig_calibration PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_calibration
  PUBLIC chaserig_core ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE apriltag::apriltag apriltag::apriltag-utils chaserig_warnings)
