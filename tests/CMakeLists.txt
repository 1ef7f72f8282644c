# Tests (GoogleTest, run by ctest) and benchmark programs (Google Benchmark), one folder per
# library. Shared recordings are read in place from ../shared/data, never copied.
include(GoogleTest)

get_filename_component(CHASERIG_SHARED_DATA "${CHASERIG_SOURCE_ROOT}/../shared/data" ABSOLUTE)

# chaserig_test(NAME [WINDOW] [SERIAL] [TIMEOUT S] SOURCES... LIBS libs...): one gtest binary, each test its own ctest
# entry. WINDOW: the binary starts its own Xvfb and draws through Mesa, so it is one entry (one
# server); under ASan its leak check is off, since Mesa's driver leaks at exit and is unloaded
# before LeakSanitizer can name it (address and undefined-behaviour checks stay on). SERIAL: what
# it measures against the wall clock must not share the 2 cores with other tests (ctest -j).
function(chaserig_test name)
  cmake_parse_arguments(T "WINDOW;SERIAL" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  set(timeout_property)
  if(T_TIMEOUT)
    set(timeout_property TIMEOUT ${T_TIMEOUT})
  endif()
  add_executable(test_${name} ${T_SOURCES})
  # A test program holds only test bodies, which are cold; what they drive (our libraries, the
  # renderers in support libraries) is not. Its files compile a few to a unit: each unit parses
  # gtest and our headers, and instantiates their templates, once for all of them.
  target_compile_options(test_${name} PRIVATE ${CHASERIG_COLD_LEVEL})
  set_target_properties(test_${name} PROPERTIES UNITY_BUILD ${CHASERIG_UNITY_TESTS}
    UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(test_${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock
    chaserig_warnings)
  target_compile_definitions(test_${name} PRIVATE
    CHASERIG_SHARED_DATA="${CHASERIG_SHARED_DATA}"
    CHASERIG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(T_WINDOW)
    add_test(NAME ${name} COMMAND test_${name})
    if(CHASERIG_SANITIZE STREQUAL "address")
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    endif()
  else()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL ${T_SERIAL}
      ${timeout_property})
  endif()
  if(T_WINDOW AND T_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

# chaserig_benchmark(NAME SOURCES... LIBS libs...): a Google Benchmark program, not a test.
function(chaserig_benchmark name)
  if(NOT CHASERIG_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(bench_${name} ${B_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${B_LIBS} benchmark::benchmark chaserig_warnings)
  target_compile_definitions(bench_${name} PRIVATE
    CHASERIG_SHARED_DATA="${CHASERIG_SHARED_DATA}")
endfunction()

add_subdirectory(core)
add_subdirectory(fitting)
add_subdirectory(acquisition)
add_subdirectory(camera)
add_subdirectory(calibration)
add_subdirectory(stimulus)
add_subdirectory(experiments)
add_subdirectory(benchmarks)
if(CHASERIG_FUZZ)
  add_subdirectory(fuzz)
endif()
