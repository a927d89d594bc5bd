sampleline_test(scenario_test SOURCES scenario_test.cc presets_test.cc strict_test.cc LIBS sampleline_scenarios FAST)
sampleline_test(scenario_extremes_test SOURCES extremes_test.cc LIBS sampleline_twin)
sampleline_test(scenario_keys_test SOURCES schema_keys_test.cc LIBS sampleline_twin sampleline_dem_lab FAST)
# The sampling-rule verdicts of the study's sweep files (scenarios/study/).
sampleline_test(study_rules_test SOURCES study_rules_test.cc LIBS sampleline_scenarios FAST)
