sampleline_test(scenario_test SOURCES scenario_test.cc presets_test.cc strict_test.cc LIBS sampleline_scenarios FAST)
sampleline_test(scenario_extremes_test SOURCES extremes_test.cc LIBS sampleline_twin)
# Every field of the Scenario (its headers read by struct_fields.cc) against the schema's keys.
sampleline_test(scenario_keys_test SOURCES schema_keys_test.cc struct_fields.cc
                LIBS sampleline_twin sampleline_dem_lab FAST)
target_compile_definitions(scenario_keys_test PRIVATE SAMPLELINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The sampling-rule verdicts of the study's sweep files (scenarios/study/).
sampleline_test(study_rules_test SOURCES study_rules_test.cc LIBS sampleline_scenarios FAST)
# The dem.* rows against the engines' configuration structs as their headers define them
# (struct_fields.cc: test support that reads the structs' members from a header's text).
sampleline_test(scenario_dem_fields_test FAST SOURCES dem_fields_test.cc struct_fields.cc
                LIBS sampleline_scenarios)
target_compile_definitions(scenario_dem_fields_test
  PRIVATE SAMPLELINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
