# messaging/dashboard/: the live browser dashboard (issue #7).
#
# The page (web/dashboard/) and Chart.js (web/node_modules, installed by scripts/setup.sh
# with `npm ci`) are embedded into the library at build time, so that the dashboard serves
# its page offline and without the source tree.

pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

include(${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake)
set(web_dir ${PROJECT_SOURCE_DIR}/web)
set(assets_cc ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cc)
sampleline_embed_assets(
  OUTPUT ${assets_cc} NAMESPACE sampleline::messaging::dashboard FUNCTION EmbeddedAssets
  HEADER messaging/dashboard/assets.h
  ASSETS index.html=${web_dir}/dashboard/index.html
         dashboard.js=${web_dir}/dashboard/dashboard.js
         check_counts.js=${web_dir}/dashboard/check_counts.js
         dashboard.css=${web_dir}/dashboard/dashboard.css
         chart.umd.js=${web_dir}/node_modules/chart.js/dist/chart.umd.js)

add_library(sampleline_dashboard event_json.cc hub.cc dashboard.cc guarded_server.cc
            connection_stream.cc listen_socket.cc work_pool.cc request_head.cc stream_slots.cc
            ${assets_cc})
# The hub's channel table (issue 33).
target_sources(sampleline_dashboard PRIVATE channel_table.cc)
target_include_directories(sampleline_dashboard PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_dashboard PUBLIC sampleline_messaging nlohmann_json::nlohmann_json
                                           PRIVATE PkgConfig::HTTPLIB Threads::Threads)
sampleline_warnings(sampleline_dashboard)
