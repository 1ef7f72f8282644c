# experiments: the chaserig program; ties every library together. Commands are split out into a
# library so the tests can drive them in-process as well as through the executable.
add_library(chaserig_experiments
  program.cpp
  commands.cpp
  file_commands.cpp
  full_program.cpp
  exit_codes.cpp
  run_seed.cpp
  presenter_choice.cpp
  point_screens.cpp
  point_capture.cpp
  session_runner.cpp
  session_fit.cpp
  dataset_shard.cpp
  progress.cpp
  session_analysis.cpp
  gnuplot.cpp
  report_figures.cpp
  report_html.cpp
  report.cpp
  report_reproduction.cpp
  command_report.cpp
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
  session_generate.cpp
  command_generate.cpp
  session_input.cpp
  session_compare.cpp
  command_compare.cpp
  resampled_path.cpp
  c3d_file.cpp
  bvh_file.cpp
  csv_file.cpp
  command_export.cpp
  protocol.cpp
  study_dataset.cpp
  terminal_keys.cpp
  operator_console.cpp
  study_summary.cpp
  study_runner.cpp
)
target_include_directories(chaserig_experiments PUBLIC ${CHASERIG_SOURCE_ROOT})
# The command files and the program around them only parse options and call the code that works.
get_target_property(experiments_sources chaserig_experiments SOURCES)
list(FILTER experiments_sources INCLUDE REGEX "^(command_.*|program|full_program|file_commands|exit_codes)\\.cpp$")
chaserig_cold_code(${experiments_sources} main.cpp main_full.cpp)
# Under a sanitizer the rest of the program's code builds at that level too (-O0, the same checks):
# it ties the libraries together and does little work itself (the work is in fitting, acquisition
# and the drivers, which keep -O1), and it is the largest library to compile.
if(NOT CHASERIG_SANITIZE STREQUAL "")
  target_compile_options(chaserig_experiments PRIVATE ${CHASERIG_COLD_LEVEL})
endif()
# toml++ (Debian's libtomlplusplus-dev) for study protocols, through its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
target_link_libraries(chaserig_experiments PUBLIC CLI11::CLI11 chaserig_stimulus chaserig_devices chaserig_device_camera chaserig_usb chaserig_acquisition
  chaserig_calibration chaserig_fitting
  PRIVATE chaserig_warnings PkgConfig::TOMLPLUSPLUS)

# Two programs, so a command on files starts fast (README: Start-up and speed). chaserig runs
# file_commands() itself: the linker takes only the objects they reach from the static libraries,
# and --as-needed drops the shared libraries those never call (OpenCV, GLFW, the drivers'). Every
# other command it execs chaserig-full, which links everything.
include(GNUInstallDirs)
add_executable(chaserig-full main_full.cpp)
target_link_libraries(chaserig-full PRIVATE chaserig_experiments chaserig_warnings)

set(CHASERIG_FULL_DIR ${CMAKE_INSTALL_LIBEXECDIR}/chaserig)
file(RELATIVE_PATH CHASERIG_FULL_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${CHASERIG_FULL_DIR}/chaserig-full)
# The executable's allocation policy (allocation_policy.hpp): a replacement operator new, so its
# own target, linked into chaserig and its test, never into a library.
add_library(chaserig_allocation_policy OBJECT allocation_policy.cpp)
target_include_directories(chaserig_allocation_policy PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_allocation_policy PRIVATE chaserig_warnings)
if(NOT CHASERIG_SANITIZE STREQUAL "")
  target_compile_definitions(chaserig_allocation_policy PUBLIC CHASERIG_SANITIZED)
endif()
add_executable(chaserig main.cpp)
target_link_libraries(chaserig PRIVATE chaserig_allocation_policy chaserig_experiments
  chaserig_warnings)
target_link_options(chaserig PRIVATE LINKER:--as-needed)
target_compile_definitions(chaserig PRIVATE CHASERIG_FULL_FROM_BIN="${CHASERIG_FULL_FROM_BIN}")
add_dependencies(chaserig chaserig-full)

install(TARGETS chaserig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS chaserig-full RUNTIME DESTINATION ${CHASERIG_FULL_DIR})
