# Unit tests on memq:// (no network).
sampleline_test(messaging_test
  SOURCES codec_test.cc decoder_test.cc lcm_bus_test.cc publisher_test.cc replay_test.cc
          log_reader_test.cc wire_check_test.cc udpm_parser_test.cc sequence_tracker_test.cc
          log_hostile_test.cc
  LIBS sampleline_messaging
  TIMING "RateLimitedBusTest.*:ReplayTest.SpeedScalesTheRecordedSpacing" FAST)

# The publishing side and subscriber of the namespace tests, a command of its own so that a
# real twin run can take its place (netns_bus_test.sh).
add_executable(messaging_bus_driver bus_driver.cc)
target_link_libraries(messaging_bus_driver PRIVATE sampleline_messaging)
sampleline_warnings(messaging_bus_driver)

# udpm inside a private network namespace (label netns; skipped only without unshare).
sampleline_test(messaging_netns_test SOURCES netns_test.cc LIBS sampleline_messaging
                LABELS netns)
# Both sides of the udpm receive test (hostile datagrams, then liblcm's sender).
add_executable(messaging_udpm_probe udpm_probe.cc)
target_link_libraries(messaging_udpm_probe PRIVATE sampleline_messaging)
sampleline_warnings(messaging_udpm_probe)
add_dependencies(messaging_netns_test messaging_bus_driver messaging_udpm_probe)
target_compile_definitions(messaging_netns_test PRIVATE
  SAMPLELINE_BUS_DRIVER="$<TARGET_FILE:messaging_bus_driver>"
  SAMPLELINE_NETNS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/netns_bus_test.sh"
  SAMPLELINE_UDPM_PROBE="$<TARGET_FILE:messaging_udpm_probe>"
  SAMPLELINE_NETNS_UDPM_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/netns_udpm_test.sh")

sampleline_benchmark(messaging_bench SOURCES messaging_bench.cc
                     LIBS sampleline_messaging sampleline_plant_models)

# The generated Java types decode what the C++ side publishes (what lcm-spy needs).
sampleline_test(messaging_java_test SOURCES java_types_test.cc LIBS sampleline_messaging
                LABELS java)
target_compile_definitions(messaging_java_test PRIVATE
  SAMPLELINE_LCM_JAR_PATH="${SAMPLELINE_LCM_JAR}"
  SAMPLELINE_JAVA_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/JavaDecodeCheck.java")
if(TARGET sampleline_lcm_jar)
  add_dependencies(messaging_java_test sampleline_lcm_jar)
endif()

# With the real plant model: needs the plant library (messaging itself uses its headers).
sampleline_test(messaging_line_test SOURCES line_bus_test.cc
                LIBS sampleline_messaging sampleline_plant_models FAST)

# The program's log commands on damaged and foreign logs (runs build/sampleline).
if(TARGET sampleline)
  sampleline_test(messaging_log_cli_test SOURCES log_cli_test.cc LIBS sampleline_messaging FAST)
  add_dependencies(messaging_log_cli_test sampleline)
  target_compile_definitions(messaging_log_cli_test PRIVATE
    SAMPLELINE_PROGRAM="$<TARGET_FILE:sampleline>"
    SAMPLELINE_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The Python log reader on a twin's log (standard library + the generated types only).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME messaging_python_reader_test
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/test_sampleline_log.py)
    set_tests_properties(messaging_python_reader_test PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SAMPLELINE_PYTHON_DIR};SAMPLELINE_PROGRAM=$<TARGET_FILE:sampleline>;SAMPLELINE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      LABELS fast)
    # The same reader on crafted logs: channel names as files, exit codes, and the records
    # it accepts against the C++ reader's (issue 33 finding 6).
    add_executable(messaging_log_records log_records_tool.cc)
    target_link_libraries(messaging_log_records PRIVATE sampleline_messaging)
    sampleline_warnings(messaging_log_records)
    foreach(suite lcm_eventlog hostile_logs)
      add_test(NAME messaging_python_${suite}_test
               COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/test_${suite}.py)
      set_tests_properties(messaging_python_${suite}_test PROPERTIES ENVIRONMENT
        "PYTHONPATH=${SAMPLELINE_PYTHON_DIR};SAMPLELINE_LOG_RECORDS=$<TARGET_FILE:messaging_log_records>"
        LABELS fast)
    endforeach()
  endif()
endif()
