# Fuzz targets (docs/reliability.md). Each target is one source file with
# LLVMFuzzerTestOneInput, seed inputs in corpus/<target>/ and reproducers in
# regressions/<target>/.
#
# sampleline_add_fuzzer(<target> SOURCES <files...> LIBS <libs...>) builds, in every build,
# <target>_regressions: the same sources with a plain main (regression_main.cc) that feeds
# every file of the corpus and the regressions to the target once, as the ctest test
# fuzz.<target>. With -DSAMPLELINE_FUZZ=ON and clang it also builds <target>_fuzz, the
# libFuzzer binary (the whole project is then compiled with ASan + UBSan, and with coverage
# where a fuzz target reaches, by the top-level CMakeLists.txt); scripts/test.sh runs each for a bounded number of
# executions (the CI smoke run).
set(SAMPLELINE_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(sampleline_add_fuzzer target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(corpus ${SAMPLELINE_FUZZ_DIR}/corpus/${target})
  set(regressions ${SAMPLELINE_FUZZ_DIR}/regressions/${target})
  set(defs SAMPLELINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(${target}_regressions ${ARG_SOURCES} ${SAMPLELINE_FUZZ_DIR}/regression_main.cc)
  target_link_libraries(${target}_regressions PRIVATE ${ARG_LIBS})
  target_include_directories(${target}_regressions PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target}_regressions PRIVATE ${defs})
  sampleline_warnings(${target}_regressions)
  add_test(NAME fuzz.${target} COMMAND ${target}_regressions ${corpus} ${regressions})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS "fuzz;fast" TIMEOUT 600
                       ENVIRONMENT "LCM_DEFAULT_URL=memq://")

  if(SAMPLELINE_FUZZ)
    add_executable(${target}_fuzz ${ARG_SOURCES})
    target_link_libraries(${target}_fuzz PRIVATE ${ARG_LIBS})
    target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${target}_fuzz PRIVATE ${defs})
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
    sampleline_warnings(${target}_fuzz)
  endif()
endfunction()

sampleline_add_fuzzer(scenario_loader
  SOURCES scenario_loader_fuzz.cc ${PROJECT_SOURCE_DIR}/twin/run_budget.cc
  LIBS sampleline_scenarios sampleline_plant_models sampleline_messaging)
sampleline_add_fuzzer(sweep_loader
  SOURCES sweep_loader_fuzz.cc ${PROJECT_SOURCE_DIR}/twin/run_budget.cc
  LIBS sampleline_scenarios sampleline_plant_models sampleline_messaging)

# The dashboard's HTTP request path (issue 33): the gatekeeper's vetting, then httplib's
# parsing and routing in GuardedServer.
if(TARGET sampleline_dashboard)
  pkg_check_modules(HTTPLIB_FUZZ REQUIRED IMPORTED_TARGET cpp-httplib)
  sampleline_add_fuzzer(http_request SOURCES http_request_fuzz.cc
                        LIBS sampleline_dashboard PkgConfig::HTTPLIB_FUZZ)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/messaging/CMakeLists.txt)
  add_subdirectory(messaging)
endif()
