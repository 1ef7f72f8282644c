chaserig_test(experiments
  SOURCES run_session_test.cpp cli_test.cpp import_test.cpp device_faults_test.cpp crash_safety_test.cpp fit_commands_test.cpp disk_full_test.cpp
  LIBS chaserig_experiments)
add_dependencies(test_experiments chaserig)
target_compile_definitions(test_experiments PRIVATE
  CHASERIG_EXE="$<TARGET_FILE:chaserig>"
  CHASERIG_TOOLS="$ENV{CHASERIG_TOOLS}")
