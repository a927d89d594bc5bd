# messaging/dashboard/: the live browser dashboard (issue #7).
#
# The page (web/dashboard/) and Chart.js (web/node_modules, installed by scripts/setup.sh
# with `npm ci`) are embedded into the library at build time, so that the dashboard serves
# its page offline and without the source tree.

pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(web_dir ${PROJECT_SOURCE_DIR}/web)
set(chart_js ${web_dir}/node_modules/chart.js/dist/chart.umd.js)
if(NOT EXISTS ${chart_js})
  # Still buildable before `npm ci`: the page then shows its tables without charts.
  message(WARNING "dashboard: ${chart_js} missing (run scripts/setup.sh); the page will have no charts")
  set(chart_js ${CMAKE_CURRENT_BINARY_DIR}/chart_missing.js)
  file(WRITE ${chart_js} "console.warn('Chart.js was not installed when sampleline was built (scripts/setup.sh)');\n")
endif()
set(dashboard_assets
    index.html=${web_dir}/dashboard/index.html
    dashboard.js=${web_dir}/dashboard/dashboard.js
    dashboard.css=${web_dir}/dashboard/dashboard.css
    chart.umd.js=${chart_js})
set(dashboard_asset_files)
foreach(entry ${dashboard_assets})
  string(REGEX REPLACE "^[^=]*=" "" file ${entry})
  list(APPEND dashboard_asset_files ${file})
endforeach()
set(assets_cc ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cc)
# "|" between entries: a ";" would not survive the command line as one argument.
string(REPLACE ";" "|" assets_arg "${dashboard_assets}")
add_custom_command(
  OUTPUT ${assets_cc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets_cc} "-DASSETS=${assets_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${dashboard_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "dashboard: embedding the page and Chart.js"
  VERBATIM)

add_library(sampleline_dashboard event_json.cc hub.cc dashboard.cc guarded_server.cc
            connection_stream.cc listen_socket.cc work_pool.cc ${assets_cc})
target_include_directories(sampleline_dashboard PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_dashboard PUBLIC sampleline_messaging nlohmann_json::nlohmann_json
                                           PRIVATE PkgConfig::HTTPLIB Threads::Threads)
sampleline_warnings(sampleline_dashboard)
