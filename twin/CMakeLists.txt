# The report page (HTML, CSS and script in one file) and Chart.js, from the npm package
# setup.sh installs, embedded into the report writer (twin/report_assets.h) by the
# dashboard's embedder, so that reports open offline.
include(${PROJECT_SOURCE_DIR}/messaging/dashboard/embed_assets.cmake)
set(report_assets_cc ${CMAKE_CURRENT_BINARY_DIR}/report_assets_embedded.cc)
sampleline_embed_assets(
  OUTPUT ${report_assets_cc} NAMESPACE sampleline::twin FUNCTION ReportAssets
  HEADER twin/report_assets.h
  ASSETS report_page.html=${CMAKE_CURRENT_SOURCE_DIR}/report_page.html
         sweep_page.html=${CMAKE_CURRENT_SOURCE_DIR}/sweep_page.html
         chart.umd.js=${PROJECT_SOURCE_DIR}/web/node_modules/chart.js/dist/chart.umd.js)

# The version, from git at build time (twin/version.h): a target that always runs and
# rewrites version.cc only when the text changes.
add_custom_target(sampleline_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DFALLBACK=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version.cc -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.cc
  COMMENT "Program version from git")

add_library(sampleline_twin
  twin.cc run_results.cc cycle_pieces.cc results_json.cc increments_csv.cc summary_table.cc
  atomic_file.cc cycle_digest.cc cycle_spool.cc report.cc report_assets.cc sweep.cc
  sweep_shards.cc timeline.cc dem_factory.cc labels.cc verdict.cc check_rates.cc run_summary.cc progress.cc
  json_parts.cc run_budget.cc json_stream.cc run_fingerprint.cc output_lock.cc run_staging.cc
  interrupt.cc run_partial.cc sweep_point.cc sweep_tables.cc sweep_verdict.cc sweep_summary.cc
  sweep_report.cc window_prediction.cc window.cc window_folder.cc window_report.cc
  cycle_figures.cc comparison.cc comparison_table.cc comparison_json.cc comparison_report.cc
  ${report_assets_cc}
  ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_dependencies(sampleline_twin sampleline_version_source)
target_include_directories(sampleline_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_twin PUBLIC sampleline_scenarios sampleline_plant_models
                      sampleline_dem sampleline_dem_liggghts sampleline_messaging sampleline_dashboard
                      nlohmann_json::nlohmann_json Threads::Threads)
sampleline_warnings(sampleline_twin)

# The calibration analyses (twin/analysis/): fits of the plant's models to the lab's and the
# particle runs' data, with their CSV readers, tables and plots.
add_library(sampleline_analysis
  analysis/csv_fields.cc analysis/landing_csv.cc analysis/landing_kernel_report.cc
  analysis/segregation_fit_plot.cc)
target_link_libraries(sampleline_analysis PUBLIC sampleline_twin sampleline_plant_fits sampleline_dem_lab)
sampleline_warnings(sampleline_analysis)

# The command line (twin/cli/): one file per subcommand; CLI11 lives here only.
# No header of it needs CLI11 (registrations take a forward-declared CLI::App).
add_library(sampleline_cli
  cli/command_support.cc cli/run_command.cc cli/sweep_command.cc cli/check_timing_command.cc
  cli/validate_command.cc cli/describe_command.cc cli/replay_command.cc
  cli/calibrate_command.cc cli/calibrate_edge_rebound.cc cli/calibrate_segregation.cc
  cli/calibrate_segregation_experiment.cc cli/compare_pass_command.cc cli/compare_pass_report.cc
  cli/dashboard_command.cc cli/compare_command.cc cli/window_command.cc)
target_link_libraries(sampleline_cli PUBLIC sampleline_analysis PRIVATE CLI11::CLI11)
sampleline_warnings(sampleline_cli)
# Parsing and dispatch only (the work is the libraries'): cold code (CMakeLists.txt).
sampleline_cold_code(sampleline_cli)

add_executable(sampleline cli/main.cc)
target_link_libraries(sampleline PRIVATE sampleline_cli CLI11::CLI11 yaml-cpp)
sampleline_warnings(sampleline)
sampleline_cold_code(sampleline)
# The program sits at the top of the build tree: ./build/sampleline.
set_target_properties(sampleline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The dashboard on its own (the same as `sampleline dashboard`; tests/web drive it).
add_executable(sampleline-dashboard cli/dashboard_main.cc)
target_link_libraries(sampleline-dashboard PRIVATE sampleline_dashboard CLI11::CLI11)
sampleline_warnings(sampleline-dashboard)
sampleline_cold_code(sampleline-dashboard)
