# ChaseRig: one library per top-level folder, dependencies flowing one way:
# fitting <- calibration <- acquisition <- stimulus <- experiments (the chaserig program).
cmake_minimum_required(VERSION 3.25)
project(chaserig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Off for users and packagers: a new compiler's false positive (GCC 12's -Wrestrict at -O3) must
# not break their build. CI (.ci/run) and scripts/ turn it on, as developers should.
option(CHASERIG_WERROR "Treat warnings as errors" OFF)
option(CHASERIG_BENCHMARKS "Build the benchmark programs" ON)
option(CHASERIG_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz)" OFF)
# Test programs build their files several to a compilation unit (about half the build time of
# the suite). Off to compile each test file on its own, as an editor's code model expects.
option(CHASERIG_UNITY_TESTS "Build each test program's files together, a few to a unit" ON)
set(CHASERIG_SANITIZE "" CACHE STRING
  "Build everything under sanitizers: address (ASan + UBSan) or thread (see scripts/sanitize)")

# Sanitizers apply to every target, libraries included, so a report points into our code.
if(CHASERIG_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(CHASERIG_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT CHASERIG_SANITIZE STREQUAL "")
  message(FATAL_ERROR "CHASERIG_SANITIZE must be address, thread or empty, not '${CHASERIG_SANITIZE}'")
endif()
# Fuzzers need coverage feedback from the parsers in our libraries, not only from the harness;
# the ignore list keeps the counters out of code no fuzzer's input reaches.
if(CHASERIG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

# lld links 5-10x faster than ld.bfd (an ASan test program: 0.9 s against 4.8 s), and a build
# links some forty programs and libraries; ld.bfd stays the linker where lld is missing.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld CHASERIG_HAVE_LLD)
if(CHASERIG_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# Code that runs once per process or only checks results (option parsing, test bodies) builds at
# -O1 (-O0 under a sanitizer) whatever the build type asks; the code it calls keeps its
# optimisation. That code is most of the build: CLI11 is header-only, so each command file
# compiles its own copy of the parser (80 % of command_run.o), and a test file is mostly gtest
# macros; at -O1 they compile in 0.7x the time of -O3, at -O0 in 0.5x of -O1.
if(CHASERIG_SANITIZE STREQUAL "")
  set(CHASERIG_COLD_LEVEL $<$<NOT:$<CONFIG:Debug>>:-O1>)
else()
  set(CHASERIG_COLD_LEVEL -O0)
endif()
# chaserig_cold_code(SOURCES...): those files of a target at the cold level.
function(chaserig_cold_code)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    PROPERTIES COMPILE_OPTIONS ${CHASERIG_COLD_LEVEL})
endfunction()

# Every target of ours gets the same warnings through this interface library.
add_library(chaserig_warnings INTERFACE)
target_compile_options(chaserig_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${CHASERIG_WERROR}>:-Werror>)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
# AprilTag is used by calibration, stimulus and their tests: found once, visible everywhere.
# Once for the whole tree: calibration and stimulus both use it, and a second call per folder
# fails with "some but not all targets defined".
find_package(apriltag REQUIRED)
if(CHASERIG_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Headers are included by folder: #include "fitting/min_jerk.hpp".
set(CHASERIG_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(fitting)
add_subdirectory(calibration)
add_subdirectory(acquisition)
add_subdirectory(stimulus)
add_subdirectory(experiments)

enable_testing()
add_subdirectory(tests)
