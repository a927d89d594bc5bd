cmake_minimum_required(VERSION 3.25)
project(sampleline VERSION 0.1.0 LANGUAGES C CXX)

# One project; each top-level folder is its own library target (docs/architecture.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAMPLELINE_WERROR "Treat warnings in our own code as errors" ON)
option(SAMPLELINE_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
# The benchmarks are no test: the sanitizer tree of CI leaves them out (scripts/test.sh).
option(SAMPLELINE_BUILD_BENCHMARKS "With the tests, build the Google Benchmark binaries" ON)
# Reliability builds (docs/reliability.md), each in a build tree of its own:
#   -DSAMPLELINE_SANITIZE=ON  everything with AddressSanitizer + UndefinedBehaviorSanitizer
#                             (gcc or clang), any report fatal;
#   -DSAMPLELINE_FUZZ=ON      clang only: everything with ASan + UBSan, libFuzzer's coverage
#                             where a fuzz target reaches (tests/fuzz/coverage_ignorelist.txt
#                             lists the rest), and the <target>_fuzz binaries. With the
#                             tests on (the default), the same tree is the sanitizer build of
#                             the unit tests: CI builds it once for both (scripts/test.sh).
option(SAMPLELINE_SANITIZE "Build with ASan + UBSan" OFF)
option(SAMPLELINE_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(SAMPLELINE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SAMPLELINE_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()
if(SAMPLELINE_SANITIZE OR SAMPLELINE_FUZZ)
  # Every target of the tree, so that a report points at the line in any library of ours. UBSan does not recover: a finding ends the run.
  set(sanitizers address,undefined)
  set(coverage_ignorelist "")
  if(SAMPLELINE_FUZZ)
    set(sanitizers fuzzer-no-link,address,undefined)
    # Coverage only where a fuzz target reaches: not the numeric kernels, the particle
    # engines or the tests' own code (the list says why and what it cost).
    set(coverage_ignorelist
        -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  endif()
  # Line tables only: the reports name file and line, at a fraction of full debug info's
  # compile and link cost (the sanitizer build is the longest step of CI, docs/reliability.md).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(sanitizer_debug_info -gline-tables-only)
  else()
    set(sanitizer_debug_info -g1)
  endif()
  add_compile_options(-fsanitize=${sanitizers} ${coverage_ignorelist} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer ${sanitizer_debug_info})
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# sampleline_cold_code(TARGET): code whose speed no run waits on, the tests' own code
# (set-up, assertions, a scripted peer; tests/CMakeLists.txt) and the command line's parsing
# and dispatch (twin/cli/), compiles at -O1 in Release and at -O0 in a sanitizer tree; the
# libraries they call keep the build's level (-O3 released, -O1 under the sanitizers). What
# it saves is compile time, mostly in headers that every such file instantiates (CLI11 is
# header-only, GoogleTest's macros): clang with the sanitizer tree's flags, CPU,
# tests/twin/cli_output_test.cc 13.4 s at -O1 and 6.1 s at -O0,
# tests/plant_models/checks_test.cc 7.3 and 3.4, twin/cli/window_command.cc 13.6 and 7.5;
# gcc, window_command.cc 10.6 s at -O3 and 7.7 s at -O1 (2026-12-25).
function(sampleline_cold_code target)
  if(SAMPLELINE_SANITIZE OR SAMPLELINE_FUZZ)
    target_compile_options(${target} PRIVATE -O0)
  else()
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
endfunction()

# Warnings apply to our targets only, never to generated or third-party code.
function(sampleline_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wold-style-cast
                                           -Wcast-align -Wunused -Woverloaded-virtual
                                           -Wnull-dereference -Wdouble-promotion)
  if(SAMPLELINE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# LCM 1.3.1 ships no CMake config (docs/platform-notes.md): library and generator by hand.
find_library(LCM_LIBRARY lcm REQUIRED)
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES IMPORTED_LOCATION "${LCM_LIBRARY}"
                                          INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")

# The layers, bottom up (docs/architecture.md): each folder's CMakeLists.txt defines its
# targets, and a target links only the layers below it.
add_subdirectory(kernel)
add_subdirectory(plant_models)
add_subdirectory(dem)
add_subdirectory(messaging)
add_subdirectory(messaging/dashboard)
add_subdirectory(scenarios)
add_subdirectory(twin)

if(SAMPLELINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets and their regression runners (ctest tests in every build).
if(SAMPLELINE_BUILD_TESTS OR SAMPLELINE_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
