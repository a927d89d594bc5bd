sampleline_test(cli_test SOURCES cli_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(cli_test sampleline)
# What run and sweep tell a user (issue 15); --vtk frames are read back by Debian's
# python3-vtk9 (scripts/setup.sh).
sampleline_test(cli_output_test SOURCES cli_output_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(cli_output_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(cli_output_test sampleline)
# `compare BASE WHATIF` (issue 27 item 1): paired differences, common random numbers.
sampleline_test(compare_test SOURCES compare_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(compare_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(compare_test sampleline)
# Sweeps tell the truth (issue 27 item 4): every point's verdict in every output, exit 1.
sampleline_test(sweep_verdict_test SOURCES sweep_verdict_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(sweep_verdict_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(sweep_verdict_test sampleline)
# `window` (issue 27 item 3): edges against the closed forms, the limiting checks.
sampleline_test(window_test SOURCES window_test.cc LIBS sampleline_scenarios nlohmann_json::nlohmann_json FAST)
target_include_directories(window_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(window_test sampleline)
sampleline_test(run_budget_test SOURCES run_budget_test.cc LIBS sampleline_twin FAST)
# A window's settings share the burdens' trips (issue 27 item 9): same results, reuse counted.
sampleline_test(pile_trip_reuse_test SOURCES pile_trip_reuse_test.cc LIBS sampleline_twin FAST)
# A window stopped early keeps what finished and resumes (issue 27 item 7).
sampleline_test(window_resume_test SOURCES window_resume_test.cc LIBS sampleline_twin FAST)
# Flat memory (issue 16): streamed cycles write what kept cycles write.
sampleline_test(cycle_stream_test SOURCES cycle_stream_test.cc LIBS sampleline_twin FAST)
# An interrupted run keeps what completed (issue 27 item 7), the stop requested by code.
sampleline_test(run_partial_test SOURCES run_partial_test.cc LIBS sampleline_twin FAST)
sampleline_test(log_timelines_test SOURCES log_timelines_test.cc LIBS sampleline_twin FAST)
# Issue 30: expected counts and the unresolved marking.
sampleline_test(expected_counts_test SOURCES expected_counts_test.cc LIBS sampleline_twin FAST)
# Issue 27 items 2 and 5: the checks of every cycle counted once, with rates and margins.
sampleline_test(check_rates_test SOURCES check_rates_test.cc LIBS sampleline_twin FAST)
add_dependencies(run_budget_test sampleline)
sampleline_test(calibrate_segregation_test SOURCES calibrate_segregation_test.cc LIBS sampleline_cli FAST)
target_include_directories(calibrate_segregation_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(calibrate_segregation_test sampleline)
sampleline_test(belt_transfer_experiment_test SOURCES belt_transfer_experiment_test.cc LIBS sampleline_cli)
# The geometric model's edge rebound measured on the particle stage (issue 12).
sampleline_test(calibrate_edge_rebound_test SOURCES calibrate_edge_rebound_test.cc LIBS sampleline_cli FAST)

# The report in a real browser (headless Chromium via playwright-core from web/).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS /usr/bin/chromium AND EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/playwright-core)
  add_test(NAME report_browser
           COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report.test.mjs)
  # COST (about its seconds here): a fresh tree has no CTestCostData, and ctest then starts
  # the tests in order of COST; the Chromium tests run one at a time (RESOURCE_LOCK), so
  # they go first, beside the unit tests, not in a serial tail (tests/web/CMakeLists.txt).
  set_tests_properties(report_browser PROPERTIES LABELS browser TIMEOUT 300
    RESOURCE_LOCK chromium COST 30
    ENVIRONMENT "SAMPLELINE_BIN=$<TARGET_FILE:sampleline>;SAMPLELINE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SAMPLELINE_BINARY_DIR=${PROJECT_BINARY_DIR};SAMPLELINE_WEB_DIR=${PROJECT_SOURCE_DIR}/web;LCM_DEFAULT_URL=memq://")
  # The sweep's page (issue 27 item 4): badges, verdict, a grid's heat map.
  add_test(NAME sweep_report_browser
           COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/sweep_report.test.mjs)
  set_tests_properties(sweep_report_browser PROPERTIES LABELS browser TIMEOUT 300
    RESOURCE_LOCK chromium COST 10
    ENVIRONMENT "SAMPLELINE_BIN=$<TARGET_FILE:sampleline>;SAMPLELINE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SAMPLELINE_WEB_DIR=${PROJECT_SOURCE_DIR}/web;LCM_DEFAULT_URL=memq://")
else()
  message(FATAL_ERROR "tests/twin: the report's browser test needs node, /usr/bin/chromium and web/node_modules/playwright-core: run ./scripts/setup.sh")
endif()

sampleline_benchmark(twin_bench SOURCES twin_bench.cc LIBS sampleline_twin)

# Issue #8: a small version of the study in CI (two aperture levels, two replicates, the
# particle stage), through the same command and page generator as the whole study. It
# starts from an empty folder (the fixture): a folder from an earlier build's run holds
# results of another configuration when a key was added since, and the sweep refuses those.
add_test(NAME study_small_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/study_small)
set_tests_properties(study_small_clean PROPERTIES LABELS study FIXTURES_SETUP study_small_dir)
add_test(NAME study_small
         COMMAND ${CMAKE_COMMAND} -E env
                 SAMPLELINE_BIN=$<TARGET_FILE:sampleline>
                 SAMPLELINE_STUDY_SWEEP=scenarios/study/ci_small.yaml
                 SAMPLELINE_STUDY_DOC=${CMAKE_CURRENT_BINARY_DIR}/study_small/study.md
                 ${PROJECT_SOURCE_DIR}/scripts/study.sh ${CMAKE_CURRENT_BINARY_DIR}/study_small/out 2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study_small PROPERTIES LABELS "browser;study" TIMEOUT 600 RESOURCE_LOCK chromium
                     COST 10 FIXTURES_REQUIRED study_small_dir
                     PASS_REGULAR_EXPRESSION "study: .*study.md written")

# The twin on udpm in a private network namespace, recorded by lcm-logger (issue #6).
if(TARGET messaging_bus_driver)
  # One test, registered directly so that it can run alone: lcm-logger keeps a
  # 30-message queue, and with Chromium tests beside it on two cores it was starved long
  # enough to drop messages (twice, on clean-clone CI runs).
  add_executable(twin_netns_test twin_netns_test.cc)
  target_link_libraries(twin_netns_test PRIVATE sampleline_messaging nlohmann_json::nlohmann_json
                                                sampleline_test_main)
  sampleline_warnings(twin_netns_test)
  sampleline_test_code(twin_netns_test)
  add_test(NAME twin_netns_test COMMAND twin_netns_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A GTEST_SKIP (no unshare here) reports as skipped, not passed.
  # COST above every other test's: a serial test waits for every running test to end, so it
  # goes first, alone for its ~25 s, rather than behind a Chromium test (tests/web).
  set_tests_properties(twin_netns_test PROPERTIES LABELS netns RUN_SERIAL TRUE TIMEOUT 300 COST 1000
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  add_dependencies(twin_netns_test sampleline messaging_bus_driver)
  target_compile_definitions(twin_netns_test PRIVATE
    SAMPLELINE_TWIN_BIN="$<TARGET_FILE:sampleline>"
    SAMPLELINE_BUS_DRIVER="$<TARGET_FILE:messaging_bus_driver>"
    SAMPLELINE_NETNS_SCRIPT="${PROJECT_SOURCE_DIR}/tests/messaging/netns_bus_test.sh")
endif()

# The soak of issue 16 (tests/twin/soak.cc): a month is a bench command
# (build/tests/twin/sampleline_soak --cycles 4320 --flat); one day of plant time runs in CI.
add_executable(sampleline_soak soak.cc)
target_link_libraries(sampleline_soak PRIVATE sampleline_twin)
sampleline_warnings(sampleline_soak)
# The bound: with the cycles streamed a day grows by <= 0 kB per cycle past its first
# quarter (docs/performance.md); keeping each cycle's record cost ~32 kB per cycle.
add_test(NAME soak_one_day COMMAND sampleline_soak --cycles 144 --max-growth-kb 8
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(soak_one_day PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "soak: pass" LABELS fast)
sampleline_test(segregation_fit_plot_test SOURCES segregation_fit_plot_test.cc LIBS sampleline_cli FAST)
# compare-pass's requests (twin/cli/compare_pass_command.h), answered by the geometric model.
sampleline_test(compare_pass_request_test SOURCES compare_pass_request_test.cc LIBS sampleline_cli FAST)
# An output folder's integrity (issue 33 findings 1 and 2, issue 27 item 8): resumes and
# reruns keyed on the configuration's fingerprint, one writer per folder, disk full.
sampleline_test(output_folder_test SOURCES output_folder_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(output_folder_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(output_folder_test sampleline)
# Interrupted runs keep what finished (issue 27 item 7): SIGINT and SIGTERM to the program.
sampleline_test(interrupted_run_test SOURCES interrupted_run_test.cc LIBS nlohmann_json::nlohmann_json FAST)
target_include_directories(interrupted_run_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(interrupted_run_test sampleline)
