# tests/web/: the live dashboard (issue #7).
#  - dashboard_hub_test, dashboard_http_test: GoogleTest, in-process and on 127.0.0.1.
#  - dashboard_browser_*: headless Chromium (playwright-core from web/node_modules) on the
#    dashboard, with a publisher on udpm://, all inside a private network namespace
#    (docs/platform-notes.md; needs root for `unshare -n`). Label "browser".
if(NOT TARGET sampleline_dashboard)
  return()
endif()

pkg_check_modules(HTTPLIB_TEST REQUIRED IMPORTED_TARGET cpp-httplib)

# Test names are prefixed "web." so that `ctest -R 'dashboard|web'` selects every test
# of the dashboard.
sampleline_test(dashboard_hub_test PREFIX "web." SOURCES dashboard_hub_test.cc LIBS sampleline_dashboard FAST)
sampleline_test(dashboard_http_test PREFIX "web." SOURCES dashboard_http_test.cc
                LIBS sampleline_dashboard PkgConfig::HTTPLIB_TEST
                TIMING "DashboardHttp.StalledBrowserSlowsNeitherTheHubNorTheOthers" FAST)
sampleline_test(pile_tracker_test PREFIX "web." SOURCES pile_tracker_test.cc LIBS sampleline_messaging FAST)
sampleline_test(dashboard_server_test PREFIX "web." SOURCES dashboard_server_test.cc LIBS sampleline_dashboard FAST)
# The gatekeeper's request vetting and stream slots (issue 33), without sockets.
sampleline_test(dashboard_request_test PREFIX "web." SOURCES request_head_test.cc stream_slots_test.cc memory_bound_test.cc
                LIBS sampleline_dashboard FAST)
# Floods on loopback (issue 17 reproducer 6): bounded in count and time, about 25 s.
sampleline_test(dashboard_flood_test PREFIX "web." SOURCES dashboard_flood_test.cc LIBS sampleline_dashboard
                LABELS "load")

# Issue 33 finding 4: forged udpm channels and sequence numbers against the dashboard, in a
# private network namespace (skipped without unshare).
if(TARGET messaging_udpm_probe AND TARGET messaging_bus_driver AND TARGET sampleline-dashboard)
  sampleline_test(dashboard_udpm_netns_test PREFIX "web." SOURCES dashboard_udpm_netns_test.cc
                  LIBS sampleline_messaging nlohmann_json::nlohmann_json LABELS netns)
  add_dependencies(dashboard_udpm_netns_test messaging_udpm_probe messaging_bus_driver
                   sampleline-dashboard)
  target_compile_definitions(dashboard_udpm_netns_test PRIVATE
    SAMPLELINE_DASHBOARD="$<TARGET_FILE:sampleline-dashboard>"
    SAMPLELINE_UDPM_PROBE="$<TARGET_FILE:messaging_udpm_probe>"
    SAMPLELINE_BUS_DRIVER="$<TARGET_FILE:messaging_bus_driver>"
    SAMPLELINE_FORGERY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/netns_udpm_forgery.sh")
endif()

# Issue 33 finding 3's attacks on the HTTP side, each with a genuine udpm publisher and
# browser, inside a private network namespace (in_netns.sh, needs root): a few seconds each.
find_program(UNSHARE_EXECUTABLE unshare)
add_executable(dashboard_attack_test dashboard_attack_test.cc)
target_link_libraries(dashboard_attack_test PRIVATE sampleline_dashboard sampleline_test_main)
sampleline_warnings(dashboard_attack_test)
sampleline_test_code(dashboard_attack_test)
if(UNSHARE_EXECUTABLE)
  add_test(NAME web.DashboardAttack
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh $<TARGET_FILE:dashboard_attack_test>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A GTEST_SKIP (outside a namespace) reports as skipped, not passed. Not serial: its probes
  # answer in milliseconds against the 1 s asserted, so it runs beside other tests; COST is
  # about its seconds (the ordering of a fresh tree, see the browser tests below).
  set_tests_properties(web.DashboardAttack PROPERTIES LABELS "netns;load;timing" COST 20
                       TIMEOUT 120 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

# A scripted run published with the twin's own publisher (the browser tests' default
# publisher until they run the twin itself; see tests/web/harness.mjs).
add_executable(sampleline-scripted-publisher scripted_publisher.cc)
target_link_libraries(sampleline-scripted-publisher PRIVATE sampleline_messaging nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(sampleline-scripted-publisher PRIVATE CLI11::CLI11)
endif()
sampleline_warnings(sampleline-scripted-publisher)
sampleline_test_code(sampleline-scripted-publisher)

find_program(NODE_EXECUTABLE node)
find_program(UNSHARE_EXECUTABLE unshare)
find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
find_program(LCM_LOGPLAYER lcm-logplayer)
set(playwright ${PROJECT_SOURCE_DIR}/web/node_modules/playwright-core/package.json)
if(NOT NODE_EXECUTABLE OR NOT UNSHARE_EXECUTABLE OR NOT CHROMIUM_EXECUTABLE OR NOT LCM_LOGPLAYER
   OR NOT EXISTS ${playwright})
  message(WARNING "tests/web: browser tests not registered (need node, unshare, chromium, "
                  "lcm-logplayer and web/node_modules/playwright-core: run scripts/setup.sh)")
  return()
endif()

set(browser_env
    "SAMPLELINE_DASHBOARD=$<TARGET_FILE:sampleline-dashboard>"
    "SAMPLELINE_SCRIPTED_PUBLISHER=$<TARGET_FILE:sampleline-scripted-publisher>"
    "SAMPLELINE_WEB_DIR=${PROJECT_SOURCE_DIR}/web"
    "SAMPLELINE_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out"
    "CHROMIUM=${CHROMIUM_EXECUTABLE}"
    "LCM_LOGPLAYER=${LCM_LOGPLAYER}")
# Issue #7: the browser tests drive the real twin (sampleline run, paced, on udpm inside
# the namespace) and compare the page with the run's results.json. The tests expect it to
# exit 0: the 0.6 m/s rule is relaxed to 0.65, since the plant's vezin meets the stream's
# outer edge at 0.635 m/s (issue 30).
if(TARGET sampleline)
  list(APPEND browser_env
    "SAMPLELINE_TWIN=$<TARGET_FILE:sampleline>"
    "SAMPLELINE_DASHBOARD_PUBLISHER=[\"$<TARGET_FILE:sampleline>\",\"run\",\"scenarios/cds_original.yaml\",\"--replicates\",\"1\",\"--cycles\",\"3\",\"--seed\",\"{seed}\",\"--realtime\",\"{realtime}\",\"--lcm-url\",\"{url}\",\"--out\",\"{out_dir}\",\"--set\",\"rules.max_cutter_speed_cm_per_s=65\"]"
    "SAMPLELINE_DASHBOARD_EXPECTED_FILE={out_dir}/cds_original/results.json"
    "SAMPLELINE_DASHBOARD_LOG_FILE={out_dir}/cds_original/replicate_1.lcmlog"
    "SAMPLELINE_DASHBOARD_EXPECTED_ADAPTER=${CMAKE_CURRENT_SOURCE_DIR}/results_adapter.mjs"
    "SAMPLELINE_DASHBOARD_REPLAY_SPEED=100")
endif()
# COST: about each test's seconds on a 2-core machine. Without CTestCostData (a fresh
# clone, as in CI) ctest starts tests in order of COST, else in the order they were added,
# which left these serial tests to the end of the run, one slot busy and the other idle
# (about 400 s of CI's wall time); first, they run beside the unit tests.
set(browser_cost_live 75)
set(browser_cost_replay 30)
set(browser_cost_reconnect 45)
set(browser_cost_piles 50)
set(browser_cost_counts 20)
foreach(name live replay reconnect piles counts)
  add_test(NAME dashboard_browser_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh ${NODE_EXECUTABLE} --test
                   --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(dashboard_browser_${name} PROPERTIES
                       ENVIRONMENT "${browser_env}" LABELS "browser" TIMEOUT 300
                       # One Chromium at a time: the machine has two cores.
                       RESOURCE_LOCK chromium COST ${browser_cost_${name}})
endforeach()
# The dashboard's check counting (web/dashboard/check_counts.js) under node, no browser.
add_test(NAME web.check_counts COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/check_counts.test.mjs)
set_tests_properties(web.check_counts PROPERTIES LABELS fast
                     ENVIRONMENT "SAMPLELINE_WEB_DIR=${PROJECT_SOURCE_DIR}/web")
