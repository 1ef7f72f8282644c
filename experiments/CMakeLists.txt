# experiments: the chaserig program; ties every library together. Commands are split out into a
# library so the tests can drive them in-process as well as through the executable.
add_library(chaserig_experiments
  commands.cpp
  exit_codes.cpp
  run_seed.cpp
  presenter_choice.cpp
  point_screens.cpp
  point_capture.cpp
  session_runner.cpp
  session_fit.cpp
  command_fit.cpp
  command_demo.cpp
  command_devices.cpp
  command_import.cpp
  command_recover.cpp
  command_retrack.cpp
  command_run.cpp
  command_pattern.cpp
  command_character.cpp
  command_version.cpp
  command_board.cpp
  paper_fit.cpp
  command_calibrate.cpp
  command_calibrate_stereo.cpp
  live_camera_frames.cpp
  camera_latency.cpp
  camera_latency_file.cpp
  window_flash_display.cpp
  command_camera_latency.cpp
  protocol.cpp
  study_dataset.cpp
  terminal_keys.cpp
  operator_console.cpp
  study_summary.cpp
  study_runner.cpp
)
target_include_directories(chaserig_experiments PUBLIC ${CHASERIG_SOURCE_ROOT})
# toml++ (Debian's libtomlplusplus-dev) for study protocols, through its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
target_link_libraries(chaserig_experiments PUBLIC CLI11::CLI11 chaserig_stimulus chaserig_devices chaserig_device_camera chaserig_usb chaserig_acquisition
  chaserig_calibration chaserig_fitting
  PRIVATE chaserig_warnings PkgConfig::TOMLPLUSPLUS)

add_executable(chaserig main.cpp)
target_link_libraries(chaserig PRIVATE chaserig_experiments chaserig_warnings)
