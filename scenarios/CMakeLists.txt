add_library(sampleline_scenarios scenario.cc schema.cc schema_stages.cc reader.cc lists.cc
                                 validate.cc sweeps.cc resolve.cc)
target_include_directories(sampleline_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_scenarios PUBLIC sampleline_plant_models PRIVATE yaml-cpp)
sampleline_warnings(sampleline_scenarios)
