chaserig_test(experiments
  SOURCES run_session_test.cpp cli_test.cpp exit_codes_test.cpp fit_frame_test.cpp import_test.cpp device_faults_test.cpp fit_commands_test.cpp disk_full_test.cpp point_calibration_test.cpp camera_latency_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments chaserig)
target_compile_definitions(test_experiments PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
# What is measured against the wall clock (a SIGKILL's loss) runs alone, so other tests do not
# starve it on a 2-core machine.
chaserig_test(experiments_realtime SERIAL
  SOURCES crash_safety_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments_realtime chaserig)
target_compile_definitions(test_experiments_realtime PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
# The chaserig program's runs with a window, under the test's own Xvfb (one process, one server).
chaserig_test(experiments_window WINDOW SERIAL
  SOURCES window_run_test.cpp window_calibration_test.cpp
  LIBS chaserig_experiments chaserig_window_test_support)
# Study protocols: the parser in-process, and `chaserig run --protocol` end to end (files, a
# kill and --resume, the BIDS validator, the console under a pseudo terminal).
chaserig_test(experiments_study
  SOURCES protocol_test.cpp study_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments_study chaserig)
target_compile_definitions(test_experiments_study PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
