find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# sampleline_test(NAME SOURCES ... LIBS ...): a GoogleTest binary discovered by ctest.
# Every test runs with LCM on the in-process memq provider (test_main.cc): no test
# touches a network unless it builds its own namespace (docs/platform-notes.md).
add_library(sampleline_test_main STATIC test_main.cc)
target_link_libraries(sampleline_test_main PUBLIC GTest::gtest GTest::gmock)
target_compile_definitions(sampleline_test_main PRIVATE
  SAMPLELINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SAMPLELINE_BINARY_DIR="${PROJECT_BINARY_DIR}")

# PREFIX P: test names "P<Suite>.<Test>" (tests/web uses "web.").
# FAST: the binary's cases carry the label `fast`, the developer's loop
# (`ctest --test-dir build -L fast -j2`, under 90 s on a 2-core machine: docs/performance.md).
# A binary is fast when it needs no browser, network namespace, LIGGGHTS, MPI or long
# particle run (those carry their own labels) and asserts no wall-clock bound.
# TIMING "Suite.Case:Suite2.*": the cases that assert a wall-clock bound (pacing, rate
# limits, a stalled client). They are discovered apart with the label `timing` and never
# `fast`: a loaded machine may break them, so they are not the developer's loop (CI runs
# every label).
# sampleline_test_code(TARGET): a test's own code (set-up, assertions, a scripted peer) is
# cold code (CMakeLists.txt, sampleline_cold_code): -O1 in Release, -O0 in the sanitizer
# tree. The code under test is the libraries', compiled as released (-O3) or as the
# sanitizer tree builds it (-O1); -O1 compiles a test about a third faster than -O3 (CPU:
# codec_test.cc 6.7 s at -O3, 4.4 s at -O1; dashboard_hub_test.cc 8.3 and 6.3), and tests
# are 60 % of the build. gcc 12's -Wmaybe-uninitialized misfires at -O1 on initializer
# lists of aggregates (a SizeClass list in bed_layers_test.cc); it stays on for the libraries.
function(sampleline_test_code target)
  sampleline_cold_code(${target})
  target_compile_options(${target} PRIVATE
                         $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
endfunction()

function(sampleline_test name)
  cmake_parse_arguments(ARG "FAST" "PREFIX;TIMING" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sampleline_test_main)
  sampleline_warnings(${name})
  sampleline_test_code(${name})
  set(labels ${ARG_LABELS})
  if(ARG_FAST)
    list(APPEND labels fast)
  endif()
  set(filter "")
  if(ARG_TIMING)
    set(filter TEST_FILTER "-${ARG_TIMING}")
    gtest_discover_tests(${name}
      DISCOVERY_MODE PRE_TEST
      TEST_PREFIX "${ARG_PREFIX}"
      TEST_FILTER "${ARG_TIMING}"
      TEST_LIST ${name}_TIMING_TESTS
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      PROPERTIES LABELS "${ARG_LABELS};timing")
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    TEST_PREFIX "${ARG_PREFIX}"
    ${filter}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${labels}")
endfunction()

# sampleline_benchmark(NAME SOURCES ... LIBS ...): a Google Benchmark binary (not a test);
# none with -DSAMPLELINE_BUILD_BENCHMARKS=OFF.
function(sampleline_benchmark name)
  if(NOT SAMPLELINE_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  sampleline_warnings(${name})
endfunction()

foreach(dir kernel plant_models dem liggghts messaging scenarios twin web)
  add_subdirectory(${dir})
endforeach()

# The layering rule (docs/architecture.md, tests/layering/layers.txt): every include points
# down, CLI11 only in the command line, no include circle among a folder's units; and the
# checker's own test, which plants an upward include and a circle in a scratch tree and
# expects them reported.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py
         --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
set_tests_properties(layering layering_self_test PROPERTIES LABELS fast TIMEOUT 60)
