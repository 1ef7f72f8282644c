chaserig_test(experiments
  SOURCES run_session_test.cpp cli_test.cpp exit_codes_test.cpp fit_frame_test.cpp import_test.cpp device_faults_test.cpp fit_commands_test.cpp fit_shard_test.cpp startup_test.cpp disk_full_test.cpp point_calibration_test.cpp camera_latency_test.cpp
    reproduction_test.cpp export_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments chaserig)
# The BVH export is checked by three.js's BVHLoader under node (scripts/setup installs both).
find_program(CHASERIG_NODE_EXE node)
target_compile_definitions(test_experiments PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}"
  CHASERIG_NODE="${CHASERIG_NODE_EXE}"
  CHASERIG_BVH_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bvh_fingertip.mjs")
# The progress reporter, and `chaserig fit DATASET` under a pseudo-terminal (forkpty: libutil).
chaserig_test(progress
  SOURCES progress_test.cpp
  LIBS chaserig_experiments util)
add_dependencies(test_progress chaserig)
target_compile_definitions(test_progress PRIVATE CHASERIG_EXE="$<TARGET_FILE:chaserig>" CHASERIG_TOOLS="")
# `chaserig report`: the demo session's report screenshotted in headless Chromium, a dataset's,
# bad input.
chaserig_test(report TIMEOUT 120
  SOURCES report_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_report chaserig)
target_compile_definitions(test_report PRIVATE CHASERIG_EXE="$<TARGET_FILE:chaserig>" CHASERIG_TOOLS="")
# What is measured against the wall clock (a SIGKILL's loss) runs alone, so other tests do not
# starve it on a 2-core machine.
chaserig_test(experiments_realtime SERIAL
  SOURCES crash_safety_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments_realtime chaserig)
target_compile_definitions(test_experiments_realtime PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
# The chaserig program's runs with a window, under the test's own Xvfb (one process, one server),
# and the window flags that choose it.
chaserig_test(experiments_window WINDOW SERIAL
  SOURCES window_run_test.cpp window_calibration_test.cpp presenter_choice_test.cpp
    ../stimulus/xvfb_environment.cpp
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
# The chaserig executable's allocation policy, linked into a test program of its own: it replaces
# the program's operator new.
chaserig_test(allocation_policy
  SOURCES allocation_policy_test.cpp
  LIBS chaserig_allocation_policy)
