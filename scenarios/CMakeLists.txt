add_library(sampleline_scenarios scenario.cc scenario_error.cc override.cc loader.cc schema.cc
                                 schema_stages.cc reader.cc utf8_text.cc lists.cc validate.cc
                                 sweeps.cc resolve.cc)
target_include_directories(sampleline_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
# The dem.* keys bind the engines' configuration itself (sampleline_dem_config, header-only),
# not a copy of it.
target_link_libraries(sampleline_scenarios PUBLIC sampleline_plant_models sampleline_dem_config
                                           PRIVATE yaml-cpp)
sampleline_warnings(sampleline_scenarios)
